# The ray-traced reflection reference (Embree, the CPU cube sampler) on analytic cases, and the
# speed/accuracy trade's expected shape on the bundled scenes.
p9_test(reference_tests
  SOURCES reference_fixture.h sampler_test.cpp reference_test.cpp tradeoff_test.cpp
  LIBS p9::tradeoff p9::reference p9::mathlib p9::testscene)
add_dependencies(reference_tests stdshaders)
