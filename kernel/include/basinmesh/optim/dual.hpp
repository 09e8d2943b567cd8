#pragma once
// Forward-mode automatic differentiation by operator overloading (Pironneau, §1; docs/REFERENCES.md): a
// value carried with its gradient with respect to N independent variables, every operation differentiated
// exactly as it runs. Seed a variable with `Dual<N>::variable(x, k)` (derivative 1 in direction k) and read
// `.d` at the end.
//
// N is fixed at compile time, or `Dual<kDynamic, Capacity>` takes the number of variables at run time
// (`variable(x, k, n)`), up to Capacity. Either way the gradient lives inline in a std::array: no operation
// allocates, and the derivative loops are plain loops over contiguous doubles the compiler vectorises. A
// run-time gradient holds n entries and zeros past them; a constant holds none (n = 0), so mixing sizes
// is exact. Forward mode is as cheap as reverse mode for a handful of variables (a quad's 8 plan
// coordinates, a cell's 24), the paper's remark.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace basinmesh::optim {

inline constexpr int kDynamic = -1;

// out[k] = f(k) for k < count, in one pass: `out` is a fresh result that nothing f reads overlaps, which the
// compiler is told (restrict), so that it vectorises the pass at any optimisation level that vectorises.
template <class F>
constexpr void each(double* __restrict out, int count, const F& f) {
  for (int k = 0; k < count; ++k) out[k] = f(k);
}

template <int N, int Capacity = N>
struct Dual {
  static_assert(N == kDynamic ? Capacity > 0 : Capacity == N, "a fixed size is its own capacity");
  static constexpr bool kFixed = N != kDynamic;

  double v = 0;                    // the value
  std::array<double, Capacity> d;  // its partial derivatives (past size(): zeros)
  int n = kFixed ? N : 0;          // how many variables (a run-time size; N when fixed)

  constexpr Dual() : d{} {}
  constexpr Dual(double value) : v(value), d{} {}  // NOLINT: a constant has no derivative
  // Variable k of `count` (count: a run-time size; ignored when fixed).
  static constexpr Dual variable(double value, int k, int count = Capacity) {
    Dual x(value);
    if constexpr (!kFixed) x.n = count;
    x.d[static_cast<std::size_t>(k)] = 1;
    return x;
  }
  [[nodiscard]] constexpr int size() const {
    if constexpr (kFixed) return N;
    return n;
  }

  constexpr Dual& operator+=(const Dual& o) {
    widen(o);
    v += o.v;
    for (int k = 0; k < size(); ++k) d[k] += o.d[k];
    return *this;
  }
  constexpr Dual& operator-=(const Dual& o) {
    widen(o);
    v -= o.v;
    for (int k = 0; k < size(); ++k) d[k] -= o.d[k];
    return *this;
  }
  constexpr Dual& operator*=(const Dual& o) {
    widen(o);
    for (int k = 0; k < size(); ++k) d[k] = d[k] * o.v + v * o.d[k];
    v *= o.v;
    return *this;
  }
  constexpr Dual& operator/=(const Dual& o) {
    widen(o);
    const double inv = 1 / o.v;
    v *= inv;
    for (int k = 0; k < size(); ++k) d[k] = (d[k] - v * o.d[k]) * inv;
    return *this;
  }
  constexpr Dual& operator+=(double b) {
    v += b;
    return *this;
  }
  constexpr Dual& operator-=(double b) {
    v -= b;
    return *this;
  }
  constexpr Dual& operator*=(double b) {
    v *= b;
    for (int k = 0; k < size(); ++k) d[k] *= b;
    return *this;
  }
  constexpr Dual& operator/=(double b) { return *this *= 1 / b; }
  constexpr Dual operator-() const { return chain(-v, -1); }
  constexpr Dual operator+() const { return *this; }

  // The value f(v) with derivative f'(v) times this one's: every function below is one.
  [[nodiscard]] constexpr Dual chain(double value, double slope) const {
    Dual r(kBlank, n);
    r.v = value;
    each(r.d.data(), size(), [&](int k) { return slope * d[k]; });
    return r;
  }

  // A result to be written whole: a fixed-size gradient is left unset, every entry is written next (no
  // operation pays for zeros it overwrites); a run-time one keeps its zeros past `count`.
  enum Blank { kBlank };
  constexpr Dual(Blank, int count) : n(count) {
    if constexpr (!kFixed) d.fill(0);
  }

 private:
  constexpr void widen(const Dual& o) {
    if constexpr (!kFixed) n = std::max(n, o.n);
  }
};

// Each result written in one pass over the gradients, straight into the value returned.
template <int N, int C>
constexpr Dual<N, C> operator+(const Dual<N, C>& a, const Dual<N, C>& b) {
  Dual<N, C> r(Dual<N, C>::kBlank, std::max(a.n, b.n));
  r.v = a.v + b.v;
  each(r.d.data(), r.size(), [&](int k) { return a.d[k] + b.d[k]; });
  return r;
}
template <int N, int C>
constexpr Dual<N, C> operator-(const Dual<N, C>& a, const Dual<N, C>& b) {
  Dual<N, C> r(Dual<N, C>::kBlank, std::max(a.n, b.n));
  r.v = a.v - b.v;
  each(r.d.data(), r.size(), [&](int k) { return a.d[k] - b.d[k]; });
  return r;
}
template <int N, int C>
constexpr Dual<N, C> operator*(const Dual<N, C>& a, const Dual<N, C>& b) {
  Dual<N, C> r(Dual<N, C>::kBlank, std::max(a.n, b.n));
  r.v = a.v * b.v;
  each(r.d.data(), r.size(), [&](int k) { return a.d[k] * b.v + a.v * b.d[k]; });
  return r;
}
template <int N, int C>
constexpr Dual<N, C> operator/(const Dual<N, C>& a, const Dual<N, C>& b) {
  Dual<N, C> r(Dual<N, C>::kBlank, std::max(a.n, b.n));
  const double inv = 1 / b.v;
  r.v = a.v * inv;
  each(r.d.data(), r.size(), [&](int k) { return (a.d[k] - r.v * b.d[k]) * inv; });
  return r;
}
template <int N, int C>
constexpr Dual<N, C> operator+(const Dual<N, C>& a, double b) {
  return a.chain(a.v + b, 1);
}
template <int N, int C>
constexpr Dual<N, C> operator+(double a, const Dual<N, C>& b) {
  return b.chain(a + b.v, 1);
}
template <int N, int C>
constexpr Dual<N, C> operator-(const Dual<N, C>& a, double b) {
  return a.chain(a.v - b, 1);
}
template <int N, int C>
constexpr Dual<N, C> operator-(double a, const Dual<N, C>& b) {
  return b.chain(a - b.v, -1);
}
template <int N, int C>
constexpr Dual<N, C> operator*(const Dual<N, C>& a, double b) {
  return a.chain(a.v * b, b);
}
template <int N, int C>
constexpr Dual<N, C> operator*(double a, const Dual<N, C>& b) {
  return b.chain(a * b.v, a);
}
template <int N, int C>
constexpr Dual<N, C> operator/(const Dual<N, C>& a, double b) {
  return a * (1 / b);
}
template <int N, int C>
constexpr Dual<N, C> operator/(double a, const Dual<N, C>& b) {
  return b.chain(a / b.v, -a / (b.v * b.v));
}

// Comparisons look at values only: a branch takes the derivative of the branch it takes.
#define BASINMESH_DUAL_COMPARISON(op)                                    \
  template <int N, int C>                                                \
  constexpr bool operator op(const Dual<N, C>& a, const Dual<N, C>& b) { \
    return a.v op b.v;                                                   \
  }                                                                      \
  template <int N, int C>                                                \
  constexpr bool operator op(const Dual<N, C>& a, double b) {            \
    return a.v op b;                                                     \
  }                                                                      \
  template <int N, int C>                                                \
  constexpr bool operator op(double a, const Dual<N, C>& b) {            \
    return a op b.v;                                                     \
  }
BASINMESH_DUAL_COMPARISON(<)
BASINMESH_DUAL_COMPARISON(>)
BASINMESH_DUAL_COMPARISON(<=)
BASINMESH_DUAL_COMPARISON(>=)
BASINMESH_DUAL_COMPARISON(==)
BASINMESH_DUAL_COMPARISON(!=)
#undef BASINMESH_DUAL_COMPARISON

template <int N, int C>
Dual<N, C> sqrt(const Dual<N, C>& a) {
  const double r = std::sqrt(a.v);
  return a.chain(r, r > 0 ? 0.5 / r : 0);  // the derivative of sqrt at 0 is taken as 0, not inf
}
template <int N, int C>
Dual<N, C> cbrt(const Dual<N, C>& a) {
  const double r = std::cbrt(a.v);
  return a.chain(r, r != 0 ? 1 / (3 * r * r) : 0);
}
template <int N, int C>
Dual<N, C> exp(const Dual<N, C>& a) {
  const double e = std::exp(a.v);
  return a.chain(e, e);
}
template <int N, int C>
Dual<N, C> log(const Dual<N, C>& a) {
  return a.chain(std::log(a.v), 1 / a.v);
}
template <int N, int C>
Dual<N, C> log10(const Dual<N, C>& a) {
  return a.chain(std::log10(a.v), 1 / (a.v * std::log(10.0)));
}
// x^p for a constant p.
template <int N, int C>
Dual<N, C> pow(const Dual<N, C>& a, double p) {
  return a.chain(std::pow(a.v, p), a.v != 0 ? p * std::pow(a.v, p - 1) : (p == 1 ? 1 : 0));
}
// b^x for a constant b > 0.
template <int N, int C>
Dual<N, C> pow(double b, const Dual<N, C>& x) {
  const double r = std::pow(b, x.v);
  return x.chain(r, r * std::log(b));
}
// a^b, a > 0: exp(b log a).
template <int N, int C>
Dual<N, C> pow(const Dual<N, C>& a, const Dual<N, C>& b) {
  return exp(b * log(a));
}
template <int N, int C>
Dual<N, C> sin(const Dual<N, C>& a) {
  return a.chain(std::sin(a.v), std::cos(a.v));
}
template <int N, int C>
Dual<N, C> cos(const Dual<N, C>& a) {
  return a.chain(std::cos(a.v), -std::sin(a.v));
}
template <int N, int C>
Dual<N, C> tan(const Dual<N, C>& a) {
  const double t = std::tan(a.v);
  return a.chain(t, 1 + t * t);
}
template <int N, int C>
Dual<N, C> asin(const Dual<N, C>& a) {
  return a.chain(std::asin(a.v), 1 / std::sqrt(1 - a.v * a.v));
}
template <int N, int C>
Dual<N, C> acos(const Dual<N, C>& a) {
  return a.chain(std::acos(a.v), -1 / std::sqrt(1 - a.v * a.v));
}
template <int N, int C>
Dual<N, C> atan(const Dual<N, C>& a) {
  return a.chain(std::atan(a.v), 1 / (1 + a.v * a.v));
}
template <int N, int C>
Dual<N, C> sinh(const Dual<N, C>& a) {
  return a.chain(std::sinh(a.v), std::cosh(a.v));
}
template <int N, int C>
Dual<N, C> cosh(const Dual<N, C>& a) {
  return a.chain(std::cosh(a.v), std::sinh(a.v));
}
template <int N, int C>
Dual<N, C> tanh(const Dual<N, C>& a) {
  const double t = std::tanh(a.v);
  return a.chain(t, 1 - t * t);
}
template <int N, int C>
Dual<N, C> abs(const Dual<N, C>& a) {
  return a.v < 0 ? -a : a;  // the derivative at 0 is the right one's
}
template <int N, int C>
Dual<N, C> fabs(const Dual<N, C>& a) {
  return abs(a);
}
// atan2(y, x), the angle of (x, y): d = (x dy - y dx) / (x^2 + y^2).
template <int N, int C>
Dual<N, C> atan2(const Dual<N, C>& y, const Dual<N, C>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<N, C> out = y * (r2 > 0 ? x.v / r2 : 0) - x * (r2 > 0 ? y.v / r2 : 0);
  out.v = std::atan2(y.v, x.v);
  return out;
}
template <int N, int C>
Dual<N, C> atan2(const Dual<N, C>& y, double x) {
  return atan2(y, Dual<N, C>(x));
}
template <int N, int C>
Dual<N, C> atan2(double y, const Dual<N, C>& x) {
  return atan2(Dual<N, C>(y), x);
}
template <int N, int C>
Dual<N, C> hypot(const Dual<N, C>& a, const Dual<N, C>& b) {
  const double h = std::hypot(a.v, b.v);
  Dual<N, C> out = a * (h > 0 ? a.v / h : 0) + b * (h > 0 ? b.v / h : 0);
  out.v = h;
  return out;
}
template <int N, int C>
Dual<N, C> min(const Dual<N, C>& a, const Dual<N, C>& b) {
  return b < a ? b : a;
}
template <int N, int C>
Dual<N, C> max(const Dual<N, C>& a, const Dual<N, C>& b) {
  return a < b ? b : a;
}

}  // namespace basinmesh::optim
