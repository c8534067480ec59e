#include "mesh/cell_interpolation.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::mesh {
// (a named namespace: unity builds join this layer's files, whose anonymous ones are one)
namespace cell_interpolation_detail {
namespace {

using Polynomial = CellInterpolation::Polynomial;
using Powers = std::array<std::uint8_t, 3>;

std::vector<Polynomial> monomials(std::initializer_list<Powers> powers) {
  std::vector<Polynomial> out;
  for (const Powers& p : powers) out.push_back({{1.0, p}});
  return out;
}

// Every product of one monomial of `a` and one of `b`.
std::vector<Polynomial> product(const std::vector<Polynomial>& a, const std::vector<Polynomial>& b) {
  std::vector<Polynomial> out;
  for (const Polynomial& x : a)
    for (const Polynomial& y : b) {
      const Powers& p = x[0].powers;
      const Powers& q = y[0].powers;
      out.push_back({{1.0, {static_cast<std::uint8_t>(p[0] + q[0]), static_cast<std::uint8_t>(p[1] + q[1]),
                            static_cast<std::uint8_t>(p[2] + q[2])}}});
    }
  return out;
}

std::vector<Polynomial> plus(std::vector<Polynomial> a, const std::vector<Polynomial>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<Polynomial> kP2rs = monomials({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {1, 1, 0}, {0, 2, 0}});
const std::vector<Polynomial> kQuadraticR = monomials({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
const std::vector<Polynomial> kQuadraticS = monomials({{0, 0, 0}, {0, 1, 0}, {0, 2, 0}});
const std::vector<Polynomial> kQuadraticT = monomials({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}});
const std::vector<Polynomial> kLinearS = monomials({{0, 0, 0}, {0, 1, 0}});
const std::vector<Polynomial> kLinearT = monomials({{0, 0, 0}, {0, 0, 1}});
const std::vector<Polynomial> kSerendipityRs = plus(kP2rs, monomials({{2, 1, 0}, {1, 2, 0}}));

// The polynomial space of each quadratic type (see the header).
std::vector<Polynomial> space_of(std::uint8_t vtk_type) {
  switch (vtk_type) {
    case 21: return kQuadraticR;
    case 22: return kP2rs;
    case 34:  // P2 and the bubble r s (1 - r - s)
      return plus(kP2rs, {{{1.0, {1, 1, 0}}, {-1.0, {2, 1, 0}}, {-1.0, {1, 2, 0}}}});
    case 23: return kSerendipityRs;
    case 28: return product(kQuadraticR, kQuadraticS);
    case 30: return product(kQuadraticR, kLinearS);
    case 24:
      return monomials({{0, 0, 0},
                        {1, 0, 0},
                        {0, 1, 0},
                        {0, 0, 1},
                        {2, 0, 0},
                        {0, 2, 0},
                        {0, 0, 2},
                        {1, 1, 0},
                        {0, 1, 1},
                        {1, 0, 1}});
    case 25:
      return plus(space_of(24), monomials({{2, 1, 0},
                                           {2, 0, 1},
                                           {1, 2, 0},
                                           {0, 2, 1},
                                           {1, 0, 2},
                                           {0, 1, 2},
                                           {1, 1, 1},
                                           {2, 1, 1},
                                           {1, 2, 1},
                                           {1, 1, 2}}));
    case 29: return product(product(kQuadraticR, kQuadraticS), kQuadraticT);
    case 33: return product(kSerendipityRs, kQuadraticT);
    case 26: return plus(product(kP2rs, kLinearT), monomials({{0, 0, 2}, {1, 0, 2}, {0, 1, 2}}));
    case 31: return product(kP2rs, kLinearT);
    case 32: return product(kP2rs, kQuadraticT);
    default: return {};
  }
}

double evaluate(const Polynomial& p, const Vec3d& r) {
  double sum = 0;
  for (const auto& [coefficient, powers] : p)
    sum += coefficient * std::pow(r.x, powers[0]) * std::pow(r.y, powers[1]) * std::pow(r.z, powers[2]);
  return sum;
}

// The inverse of the n x n matrix `a` (row-major), by Gauss-Jordan elimination with
// partial pivoting.
std::vector<double> inverse(std::vector<double> a, std::size_t n) {
  std::vector<double> inv(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) inv[i * n + i] = 1;
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[pivot * n + c])) pivot = r;
    if (std::abs(a[pivot * n + c]) < 1e-12) fail("internal: a cell's shape functions are not unisolvent");
    for (std::size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[pivot * n + k]), std::swap(inv[c * n + k], inv[pivot * n + k]);
    const double d = a[c * n + c];
    for (std::size_t k = 0; k < n; ++k) a[c * n + k] /= d, inv[c * n + k] /= d;
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c || a[r * n + c] == 0) continue;
      const double f = a[r * n + c];
      for (std::size_t k = 0; k < n; ++k) a[r * n + k] -= f * a[c * n + k], inv[r * n + k] -= f * inv[c * n + k];
    }
  }
  return inv;
}

}  // namespace
}  // namespace cell_interpolation_detail

CellInterpolation::CellInterpolation(std::uint8_t vtk_type, const LagrangeDegrees& degrees, std::vector<Vec3d> nodes,
                                     std::vector<Polynomial> basis)
    : vtk_type_(vtk_type), degrees_(degrees), nodes_(std::move(nodes)), basis_(std::move(basis)) {
  if (is_lagrange(vtk_type)) {
    lattice_ = lagrange_lattice(vtk_type, degrees);
    return;
  }
  // Transposed Vandermonde matrix: row j is basis function j at every node.
  const std::size_t n = nodes_.size();
  std::vector<double> vt(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) vt[j * n + i] = cell_interpolation_detail::evaluate(basis_[j], nodes_[i]);
  inverse_ = cell_interpolation_detail::inverse(std::move(vt), n);
}

const CellInterpolation* CellInterpolation::of(std::uint8_t vtk_type, const LagrangeDegrees& degrees) {
  static std::mutex mutex;
  static std::map<std::tuple<std::uint8_t, int, int, int>, std::unique_ptr<CellInterpolation>> cache;
  const bool lagrange = is_lagrange(vtk_type);
  const auto key = lagrange ? std::tuple{vtk_type, degrees[0], degrees[1], degrees[2]} : std::tuple{vtk_type, 0, 0, 0};
  const std::lock_guard lock(mutex);
  if (const auto at = cache.find(key); at != cache.end()) return at->second.get();
  std::unique_ptr<CellInterpolation> made;
  if (lagrange) {
    std::vector<Vec3d> nodes;
    for (const LatticePoint& p : lagrange_lattice(vtk_type, degrees)) nodes.push_back(lagrange_parametric(degrees, p));
    made = std::make_unique<CellInterpolation>(vtk_type, degrees, std::move(nodes), std::vector<Polynomial>{});
  } else {
    std::vector<Polynomial> basis = cell_interpolation_detail::space_of(vtk_type);
    std::vector<Vec3d> nodes = nonlinear_parametric_nodes(vtk_type);
    if (basis.empty() || basis.size() != nodes.size()) return nullptr;
    made = std::make_unique<CellInterpolation>(vtk_type, LagrangeDegrees{}, std::move(nodes), std::move(basis));
  }
  return cache.emplace(key, std::move(made)).first->second.get();
}

void CellInterpolation::weights(const Vec3d& r, std::span<double> out) const {
  if (!lattice_.empty()) return lagrange_shape_functions(vtk_type_, degrees_, lattice_, r, out);
  const std::size_t n = nodes_.size();
  std::vector<double> b(n);
  for (std::size_t j = 0; j < n; ++j) b[j] = cell_interpolation_detail::evaluate(basis_[j], r);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j) sum += inverse_[i * n + j] * b[j];
    out[i] = sum;
  }
}

}  // namespace strata::mesh
