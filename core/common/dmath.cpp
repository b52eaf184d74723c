#include "core/common/dmath.hpp"

#include <cmath>
#include <limits>

namespace namo::common {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Minimax coefficients of the fdlibm kernels on [-pi/4, pi/4].
constexpr double kS1 = -1.66666666666666324348e-01;
constexpr double kS2 = 8.33333333332248946124e-03;
constexpr double kS3 = -1.98412698298579493134e-04;
constexpr double kS4 = 2.75573137070700676789e-06;
constexpr double kS5 = -2.50507602534068634195e-08;
constexpr double kS6 = 1.58969099521155010221e-10;
constexpr double kC1 = 4.16666666666666019037e-02;
constexpr double kC2 = -1.38888888888741095749e-03;
constexpr double kC3 = 2.48015872894767294178e-05;
constexpr double kC4 = -2.75573143513906633035e-07;
constexpr double kC5 = 2.08757232129817482790e-09;
constexpr double kC6 = -1.13596475577881948265e-11;

// pi/2 split in three parts (Cody-Waite), each exact when multiplied by n < 2^20+.
constexpr double kInvPio2 = 6.36619772367581382433e-01;
constexpr double kPio2_1 = 1.57079632673412561417e+00;
constexpr double kPio2_2 = 6.07710050630396597660e-11;
constexpr double kPio2_3 = 2.02226624871116645580e-21;

// sin of x + y on [-pi/4, pi/4], y the tail of the reduced argument.
double kernelSin(double x, double y) {
  const double z = x * x;
  const double v = z * x;
  const double r = kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)));
  return x - ((z * (0.5 * y - v * r) - y) - v * kS1);
}

double kernelCos(double x, double y) {
  const double z = x * x;
  const double r = z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  return w + (((1.0 - w) - hz) + (z * r - x * y));
}

// x = n * pi/2 + (hi + lo); returns n mod 4, or -1 for unusable input.
int reduce(double x, double* hi, double* lo) {
  if (!(std::fabs(x) <= 1e9)) return -1;  // NaN, inf, absurdly large
  if (std::fabs(x) <= 7.85398163397448278999e-01) {
    *hi = x;
    *lo = 0.0;
    return 0;
  }
  const double n = std::floor(x * kInvPio2 + 0.5);
  // Three-step subtraction keeps about 150 bits of pi/2.
  const double r1 = x - n * kPio2_1;
  const double w1 = n * kPio2_2;
  const double r2 = r1 - w1;
  const double w1tail = (r1 - r2) - w1;
  const double w2 = n * kPio2_3;
  const double r3 = r2 - w2;
  *hi = r3;
  *lo = ((r2 - r3) - w2) + w1tail;
  const long long q = static_cast<long long>(n);
  return static_cast<int>(((q % 4) + 4) % 4);
}

constexpr double kAtanHi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                               9.82793723247329054082e-01, 1.57079632679489655800e+00};
constexpr double kAtanLo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                               1.39033110312309984516e-17, 6.12323399573676603587e-17};
constexpr double kAT[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01,
                            1.42857142725034663711e-01,  -1.11111104054623557880e-01,
                            9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                            6.66107313738753120669e-02,  -5.83357013379057348645e-02,
                            4.97687799461593236017e-02,  -3.65315727442169155270e-02,
                            1.62858201153657823623e-02};
constexpr double kPiLo = 1.2246467991473531772e-16;

}  // namespace

void dsincos(double x, double* s, double* c) {
  double hi = 0.0;
  double lo = 0.0;
  const int q = reduce(x, &hi, &lo);
  if (q < 0) {
    *s = kNaN;
    *c = kNaN;
    return;
  }
  const double ks = kernelSin(hi, lo);
  const double kc = kernelCos(hi, lo);
  switch (q) {
    case 0: *s = ks; *c = kc; break;
    case 1: *s = kc; *c = -ks; break;
    case 2: *s = -ks; *c = -kc; break;
    default: *s = -kc; *c = ks; break;
  }
}

double dsin(double x) {
  double s = 0.0;
  double c = 0.0;
  dsincos(x, &s, &c);
  return s;
}

double dcos(double x) {
  double s = 0.0;
  double c = 0.0;
  dsincos(x, &s, &c);
  return c;
}

double datan(double x) {
  if (std::isnan(x)) return x;
  const bool negative = std::signbit(x);
  double ax = std::fabs(x);
  if (ax >= 7.3786976294838206464e19) {  // 2^66: atan is pi/2 to the last bit
    const double z = kAtanHi[3] + kAtanLo[3];
    return negative ? -z : z;
  }
  int id = -1;
  if (ax < 0.4375) {
    if (ax < 7.450580596923828125e-9) return x;  // 2^-27: atan(x) == x
  } else if (ax < 1.1875) {
    if (ax < 0.6875) {
      id = 0;
      ax = (2.0 * ax - 1.0) / (2.0 + ax);
    } else {
      id = 1;
      ax = (ax - 1.0) / (ax + 1.0);
    }
  } else if (ax < 2.4375) {
    id = 2;
    ax = (ax - 1.5) / (1.0 + 1.5 * ax);
  } else {
    id = 3;
    ax = -1.0 / ax;
  }
  const double z = ax * ax;
  const double w = z * z;
  const double s1 = z * (kAT[0] + w * (kAT[2] + w * (kAT[4] + w * (kAT[6] + w * (kAT[8] + w * kAT[10])))));
  const double s2 = w * (kAT[1] + w * (kAT[3] + w * (kAT[5] + w * (kAT[7] + w * kAT[9]))));
  double result = 0.0;
  if (id < 0) {
    result = ax - ax * (s1 + s2);
  } else {
    result = kAtanHi[id] - ((ax * (s1 + s2) - kAtanLo[id]) - ax);
  }
  return negative ? -result : result;
}

double datan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const int m = (std::signbit(y) ? 1 : 0) | (std::signbit(x) ? 2 : 0);
  if (y == 0.0) {
    switch (m) {
      case 0:
      case 1: return y;  // atan(+-0, +anything) = +-0
      case 2: return kPi;
      default: return -kPi;
    }
  }
  if (x == 0.0) return m & 1 ? -kHalfPi : kHalfPi;
  if (std::isinf(x)) {
    if (std::isinf(y)) {
      switch (m) {
        case 0: return kPi / 4.0;
        case 1: return -kPi / 4.0;
        case 2: return 3.0 * kPi / 4.0;
        default: return -3.0 * kPi / 4.0;
      }
    }
    switch (m) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return kPi;
      default: return -kPi;
    }
  }
  if (std::isinf(y)) return m & 1 ? -kHalfPi : kHalfPi;
  const double z = datan(std::fabs(y / x));
  switch (m) {
    case 0: return z;
    case 1: return -z;
    case 2: return kPi - (z - kPiLo);
    default: return (z - kPiLo) - kPi;
  }
}

double wrapAngle(double a) {
  if (!std::isfinite(a)) return kNaN;
  if (a >= -kPi && a < kPi) return a;
  double r = std::fmod(a + kPi, kTwoPi);  // exact
  if (r < 0.0) r += kTwoPi;
  return r - kPi;
}

}  // namespace namo::common
