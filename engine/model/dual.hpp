#pragma once
// Forward-mode automatic differentiation: a value with its N partial
// derivatives, and a complex number over any real scalar. The position
// derivatives of docs/model.md §6 (sca) instantiate the model's formulas with
// Dual<3> (one UAV's x, y, H at a time), so each derivative is the exact
// chain rule of the formula evaluated, to rounding, with no step size.
// The arithmetic is forced inline: a Complex<Dual<3>> is 64 bytes, and a
// product out of line passes its operands and result through memory.
#include <array>
#include <cmath>

namespace isac::model {

template <int N>
struct Dual {
  double v = 0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely with variables
  // The variable with index i (derivative 1 along i, 0 along the others).
  static Dual variable(double value, int i) {
    Dual x(value);
    x.d[i] = 1.0;
    return x;
  }
  // a * this + b * o, the building block of every rule below.
  [[gnu::always_inline]] static Dual chain(double value, double a, const Dual& x) {
    Dual r(value);
    for (int i = 0; i < N; ++i) r.d[i] = a * x.d[i];
    return r;
  }

  [[gnu::always_inline]] Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  [[gnu::always_inline]] Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  [[gnu::always_inline]] Dual& operator*=(const Dual& o) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
  [[gnu::always_inline]] Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    v *= inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - v * o.d[i]) * inv;
    return *this;
  }
};

template <int N>
[[gnu::always_inline]] inline Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator+(double b, Dual<N> a) {
  a.v += b;
  return a;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator-(double b, const Dual<N>& a) {
  return Dual<N>::chain(b - a.v, -1.0, a);
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator-(const Dual<N>& a) {
  return Dual<N>::chain(-a.v, -1.0, a);
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator*(Dual<N> a, double b) {
  a.v *= b;
  for (double& x : a.d) x *= b;
  return a;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator*(double b, Dual<N> a) {
  return a * b;
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator/(Dual<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
[[gnu::always_inline]] inline Dual<N> operator/(double b, const Dual<N>& a) {
  const double r = b / a.v;
  return Dual<N>::chain(r, -r / a.v, a);
}
template <int N>
bool operator<(const Dual<N>& a, const Dual<N>& b) {
  return a.v < b.v;
}

template <int N>
Dual<N> sqrt(const Dual<N>& a) {
  const double r = std::sqrt(a.v);
  return Dual<N>::chain(r, r > 0 ? 0.5 / r : 0.0, a);
}
template <int N>
Dual<N> exp(const Dual<N>& a) {
  const double r = std::exp(a.v);
  return Dual<N>::chain(r, r, a);
}
template <int N>
Dual<N> log(const Dual<N>& a) {
  return Dual<N>::chain(std::log(a.v), 1.0 / a.v, a);
}
template <int N>
Dual<N> sin(const Dual<N>& a) {
  return Dual<N>::chain(std::sin(a.v), std::cos(a.v), a);
}
template <int N>
Dual<N> cos(const Dual<N>& a) {
  return Dual<N>::chain(std::cos(a.v), -std::sin(a.v), a);
}
// atan2(y, x) with d = (x dy - y dx) / (x^2 + y^2).
template <int N>
Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  Dual<N> r(std::atan2(y.v, x.v));
  const double q = x.v * x.v + y.v * y.v;
  if (q > 0)
    for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / q;
  return r;
}
// sqrt(x^2 + y^2); at the origin, where it has no derivative, the zero
// subgradient.
template <int N>
Dual<N> hypot(const Dual<N>& x, const Dual<N>& y) {
  Dual<N> r(std::hypot(x.v, y.v));
  if (r.v > 0)
    for (int i = 0; i < N; ++i) r.d[i] = (x.v * x.d[i] + y.v * y.d[i]) / r.v;
  return r;
}

inline double value(double x) {
  return x;
}
template <int N>
double value(const Dual<N>& x) {
  return x.v;
}

// A complex number over the real scalar T (std::complex is only specified
// for the floating-point types).
template <typename T>
struct Complex {
  T re{}, im{};

  Complex() = default;
  Complex(T r, T i) : re(r), im(i) {}
  [[gnu::always_inline]] Complex& operator+=(const Complex& o) {
    re += o.re;
    im += o.im;
    return *this;
  }
};

template <typename T>
[[gnu::always_inline]] inline Complex<T> operator+(Complex<T> a, const Complex<T>& b) {
  return a += b;
}
template <typename T>
[[gnu::always_inline]] inline Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return {a.re - b.re, a.im - b.im};
}
template <typename T>
[[gnu::always_inline]] inline Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
// A real scalar times a complex number; the result has the scalar type of
// the product (a constant times a Complex<Dual> is a Complex<Dual>).
template <typename T, typename S>
[[gnu::always_inline]] inline auto operator*(const S& s, const Complex<T>& a)
    -> Complex<decltype(a.re * s)> {
  return {a.re * s, a.im * s};
}
template <typename T>
[[gnu::always_inline]] inline Complex<T> operator/(const Complex<T>& a, const Complex<T>& b) {
  const T q = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / q, (a.im * b.re - a.re * b.im) / q};
}
template <typename T>
[[gnu::always_inline]] inline Complex<T> conj(const Complex<T>& a) {
  return {a.re, -a.im};
}
// |a|^2.
template <typename T>
[[gnu::always_inline]] inline T norm(const Complex<T>& a) {
  return a.re * a.re + a.im * a.im;
}
// exp(j phase).
template <typename T>
Complex<T> phasor(const T& phase) {
  using std::cos;
  using std::sin;
  return {cos(phase), sin(phase)};
}

}  // namespace isac::model
