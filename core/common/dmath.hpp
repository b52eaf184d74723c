// Deterministic elementary functions. The C libraries of the targets (glibc
// on x86-64 with its FMA variants, glibc on aarch64, picolibc on Cortex-M7)
// do not promise the same last bit for sin, cos or atan2; these do, because
// they are plain IEEE arithmetic compiled with -ffp-contract=off. They follow
// the classic fdlibm kernels (error below 1 ulp on the reduced range). sqrt,
// fabs, floor and fmod are exact in IEEE arithmetic and come from <cmath>.
// Every angle computation in core/ uses these.
#pragma once

namespace namo::common {

inline constexpr double kPi = 3.14159265358979311600e+00;
inline constexpr double kHalfPi = 1.57079632679489655800e+00;
inline constexpr double kTwoPi = 6.28318530717958623200e+00;

// Angles [rad]. |x| beyond 1e9 rad has no meaning here and returns NaN, as do
// NaN and infinite inputs.
[[nodiscard]] double dsin(double x);
[[nodiscard]] double dcos(double x);
// Both at once: one range reduction.
void dsincos(double x, double* s, double* c);
[[nodiscard]] double datan(double x);
// Quadrant-correct atan(y / x) in [-pi, pi], with the C99 special cases.
[[nodiscard]] double datan2(double y, double x);
// Wraps to [-pi, pi).
[[nodiscard]] double wrapAngle(double a);

}  // namespace namo::common
