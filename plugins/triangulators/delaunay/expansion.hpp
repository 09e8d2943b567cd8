#pragma once
// Exact floating-point expansion arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", 1997): a value is a sum of non-overlapping doubles in
// increasing magnitude, so sums and products of doubles are exact. Capacities are compile-time, so
// nothing is allocated; zero components are dropped, so a product of exact differences stays short.
// Needs IEEE double rounding with no contraction into FMA (the library builds with -ffp-contract=off).
#include <array>
#include <cstddef>

namespace basinmesh::delaunay {

// a + b = x + y exactly, x the rounded sum.
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// |a| >= |b| (or a == 0): a + b = x + y exactly, in three operations.
inline void fast_two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  y = b - (x - a);
}

inline void two_diff(double a, double b, double& x, double& y) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

// Veltkamp's split: a = hi + lo, each with at most 26 significant bits.
inline void split(double a, double& hi, double& lo) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double c = kSplitter * a;
  hi = c - (c - a);
  lo = a - hi;
}

// a * b = x + y exactly (Dekker).
inline void two_product(double a, double b, double& x, double& y) {
  x = a * b;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  y = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
}

template <std::size_t N>
struct Expansion {
  std::array<double, N> terms{};
  std::size_t size = 0;

  [[nodiscard]] double most_significant() const { return size == 0 ? 0.0 : terms[size - 1]; }
  void push(double t) {
    if (t != 0.0) terms[size++] = t;
  }
};

inline Expansion<2> exact_difference(double a, double b) {
  double x, y;
  two_diff(a, b, x, y);
  Expansion<2> e;
  e.push(y);
  e.push(x);
  return e;
}

// e + f (Shewchuk's fast_expansion_sum_zeroelim, reading no term past either end).
template <std::size_t N, std::size_t M>
Expansion<N + M> operator+(const Expansion<N>& e, const Expansion<M>& f) {
  Expansion<N + M> h;
  if (e.size == 0 || f.size == 0) {
    for (std::size_t i = 0; i < e.size; ++i) h.terms[h.size++] = e.terms[i];
    for (std::size_t i = 0; i < f.size; ++i) h.terms[h.size++] = f.terms[i];
    return h;
  }
  std::size_t i = 0, j = 0;
  // The next term of the merge by increasing magnitude.
  auto next = [&]() {
    if (j >= f.size || (i < e.size && ((f.terms[j] > e.terms[i]) == (f.terms[j] > -e.terms[i])))) return e.terms[i++];
    return f.terms[j++];
  };
  double q = next();
  double qnew, hh;
  if (i + j < e.size + f.size) {
    fast_two_sum(next(), q, qnew, hh);
    q = qnew;
    h.push(hh);
  }
  while (i + j < e.size + f.size) {
    two_sum(q, next(), qnew, hh);
    q = qnew;
    h.push(hh);
  }
  if (q != 0.0 || h.size == 0) h.terms[h.size++] = q;
  return h;
}

// e * b (Shewchuk's scale_expansion_zeroelim).
template <std::size_t N>
Expansion<2 * N> scale(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  if (e.size == 0) return h;
  double q, hh;
  two_product(e.terms[0], b, q, hh);
  h.push(hh);
  for (std::size_t i = 1; i < e.size; ++i) {
    double p1, p0, sum;
    two_product(e.terms[i], b, p1, p0);
    two_sum(q, p0, sum, hh);
    h.push(hh);
    fast_two_sum(p1, sum, q, hh);
    h.push(hh);
  }
  if (q != 0.0 || h.size == 0) h.terms[h.size++] = q;
  return h;
}

template <std::size_t N>
Expansion<N> operator-(const Expansion<N>& e) {
  Expansion<N> h = e;
  for (std::size_t i = 0; i < h.size; ++i) h.terms[i] = -h.terms[i];
  return h;
}

template <std::size_t N, std::size_t M>
Expansion<N + M> operator-(const Expansion<N>& e, const Expansion<M>& f) {
  return e + (-f);
}

// e * f: the sum of e scaled by each term of f.
template <std::size_t N, std::size_t M>
Expansion<2 * N * M> operator*(const Expansion<N>& e, const Expansion<M>& f) {
  Expansion<2 * N * M> h;
  for (std::size_t j = 0; j < f.size; ++j) {
    const auto part = scale(e, f.terms[j]);
    const auto sum = h + part;
    h.size = sum.size;
    for (std::size_t k = 0; k < sum.size; ++k) h.terms[k] = sum.terms[k];
  }
  return h;
}

}  // namespace basinmesh::delaunay
