return vec4(a());
