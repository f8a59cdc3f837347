// includes a file that does not exist
float f() { return 0.0; }
  #include "lib/nope.glsl"
