"""Layer 0: what every layer uses and nothing of smartx: errors, checks, safe io, timers, the host, plugin lookup."""
