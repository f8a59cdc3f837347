// b is found next to a (the including file), not next to main
float b() { return 1.0; }
