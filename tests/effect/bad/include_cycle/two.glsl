// two includes one

    #include "one.glsl"
