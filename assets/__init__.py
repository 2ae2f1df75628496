"""smartx's data: the embedded YCB subset and the shipped segmenter (package ``smartx_assets``).

Installed beside ``smartx`` so a wheel carries it; found at run time with
``importlib.resources``. Nothing here is code.
"""
