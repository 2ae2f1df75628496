"""Layer 2: the simulated world: the Scene protocol and SceneSpec, clutter generation, cameras, pushes.

The backends themselves are plugins (``smartx_pybullet``, ``smartx_mujoco``) found by entry point."""
