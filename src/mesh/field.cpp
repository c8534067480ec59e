#include "mesh/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"

namespace strata::mesh {

std::string_view association_name(Association association) {
  switch (association) {
    case Association::Point: return "point";
    case Association::Cell: return "cell";
    case Association::Global: break;
  }
  return "global";
}

std::pair<double, double> value_range(const DataArray& data, int component) {
  using Range = std::pair<double, double>;
  const Range empty{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  return data.visit([&](auto view) {
    const int nc = view.components();
    auto chunk = [&](std::size_t begin, std::size_t end) {
      Range r = empty;
      for (std::size_t i = begin; i < end; ++i) {
        double v;
        if (component >= 0 || nc == 1) {
          v = static_cast<double>(view(i, component >= 0 ? component : 0));
        } else {
          double sum = 0;
          for (int c = 0; c < nc; ++c) {
            const double x = static_cast<double>(view(i, c));
            sum += x * x;
          }
          v = std::sqrt(sum);
        }
        if (std::isnan(v)) continue;
        r.first = std::min(r.first, v);
        r.second = std::max(r.second, v);
      }
      return r;
    };
    return reduce(IndexRange{0, view.size()}, empty, chunk, [](Range a, Range b) {
      return Range{std::min(a.first, b.first), std::max(a.second, b.second)};
    });
  });
}

void FieldSet::add(Field field) {
  for (auto& existing : fields_) {
    if (existing.name == field.name && existing.association == field.association) {
      existing = std::move(field);
      return;
    }
  }
  fields_.push_back(std::move(field));
}

const Field* FieldSet::find(std::string_view name, Association association) const {
  for (const auto& field : fields_)
    if (field.name == name && field.association == association) return &field;
  return nullptr;
}

bool FieldSet::remove(std::string_view name, Association association) {
  const auto it = std::find_if(fields_.begin(), fields_.end(),
                               [&](const Field& f) { return f.name == name && f.association == association; });
  if (it == fields_.end()) return false;
  fields_.erase(it);
  return true;
}

const Field* FieldSet::find(std::string_view name) const {
  if (const Field* f = find(name, Association::Point)) return f;
  return find(name, Association::Cell);
}

void FieldSet::set_aside(SetAsideArray array) {
  for (const auto& a : set_aside_)
    if (a.name == array.name && a.association == array.association) return;
  set_aside_.push_back(std::move(array));
}

const Field& FieldSet::get(std::string_view name) const {
  if (const Field* f = find(name)) return *f;
  for (const auto& a : set_aside_)
    if (a.name == name)
      fail("'{}' is a {} {} array of {} components, which strata read past: {}", name, association_name(a.association),
           a.type, a.components, a.reason);
  fail("no field named '{}' (fields present: {})", name, fields_.empty() ? "none" : describe());
}

std::string FieldSet::describe() const {
  std::string out;
  for (const auto& field : fields_) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{} ({})", field.name, association_name(field.association));
  }
  for (std::size_t i = 0; i < set_aside_.size(); ++i) {
    const SetAsideArray& a = set_aside_[i];
    out += i == 0 ? "; read past: " : ", ";
    out += fmt::format("{} ({} {} x {}: {})", a.name, association_name(a.association), a.type, a.components, a.reason);
  }
  return out;
}

}  // namespace strata::mesh
