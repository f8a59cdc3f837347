# The viewer arrives with the viewer issue; the windowed context (engine/gl/window_context) is
# already exercised by tests/gl.
