// Proves that raylab::numerics (-ffp-contract=off, cmake/RaylabFlags.cmake) keeps `a * b + c`
// as two roundings even when the compiler may use FMA instructions (this file is built with
// -O2 -mfma). Without the flag, g++ fuses the expression and the result below changes.

#include <cpuid.h>

#include <catch2/catch.hpp>

namespace {

bool cpu_has_fma() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(1, &eax, &ebx, &ecx, &edx) == 0) {
    return false;
  }
  return (ecx & bit_FMA) != 0;
}

// Kept out of line and fed through volatile so the compiler cannot fold it at compile time.
__attribute__((noinline)) double multiply_add(double a, double b, double c) { return a * b + c; }

}  // namespace

TEST_CASE("a * b + c is not fused into one FMA rounding", "[numerics]") {
  if (!cpu_has_fma()) {
    WARN("this CPU has no FMA instructions: the -mfma build cannot run the check");
    return;
  }
  // a = 1 + 2^-30; a*a = 1 + 2^-29 + 2^-60 exactly. Rounded to double that is 1 + 2^-29, so
  // two roundings give a*a - (1 + 2^-29) = 0, while a fused multiply-add keeps the 2^-60.
  volatile double a = 1.0 + 0x1p-30;
  volatile double c = -(1.0 + 0x1p-29);
  CHECK(multiply_add(a, a, c) == 0.0);
}
