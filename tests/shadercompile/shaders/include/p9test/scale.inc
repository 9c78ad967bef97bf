// Included from tint.inc by a path relative to it.
#define P9TEST_SCALE 0.5
