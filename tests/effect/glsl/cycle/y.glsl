float y() { return 0.0; }
  #include "x.glsl"
