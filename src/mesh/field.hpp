// Fields: named arrays attached to a mesh's points or cells.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/data_array.hpp"

namespace strata::mesh {

/// Point and cell fields have one tuple per point or cell; global fields (VTK's FieldData)
/// belong to the whole dataset and have any number of tuples.
enum class Association : std::uint8_t { Point, Cell, Global };

std::string_view association_name(Association association);

struct Field {
  std::string name;
  Association association = Association::Point;
  DataArray data;  ///< one tuple per point or per cell, any element type and component count
};

/// An array a reader read past because strata cannot hold it as a field: text (VTK's
/// String arrays, Exodus' QA records) or tuples wider than kMaxComponents. Kept by name, so
/// that `strata info` lists it and a command that asks for it is told why it is missing.
struct SetAsideArray {
  std::string name;
  Association association = Association::Global;
  std::string type;             ///< as the file names it: "String", "Float64", ...
  std::uint64_t components = 1;
  std::string reason;           ///< "text", "33 components (strata holds 1 to 9)"
};

/// Minimum and maximum over all tuples: of the component `component`, or of the magnitude
/// when component is -1 (the default for vectors, as ParaView shows it). NaNs are skipped;
/// an empty array gives {+inf, -inf}.
std::pair<double, double> value_range(const DataArray& data, int component);

/// Fields kept in insertion order (files round-trip in the same order).
class FieldSet {
 public:
  /// Adds a field, replacing one of the same name and association.
  void add(Field field);
  const Field* find(std::string_view name, Association association) const;
  /// Finds by name, point fields first.
  const Field* find(std::string_view name) const;
  /// Like find, but throws strata::Error listing the fields present (or saying why an
  /// array of that name was set aside).
  const Field& get(std::string_view name) const;
  /// Removes the field of that name and association; false when there is none.
  bool remove(std::string_view name, Association association);
  /// Notes an array that was read past (once per name and association).
  void set_aside(SetAsideArray array);
  const std::vector<SetAsideArray>& set_aside() const { return set_aside_; }
  const std::vector<Field>& all() const { return fields_; }
  bool empty() const { return fields_.empty(); }
  std::size_t size() const { return fields_.size(); }
  /// "a (point), b (cell)" — for error messages.
  std::string describe() const;

 private:
  std::vector<Field> fields_;
  std::vector<SetAsideArray> set_aside_;
};

}  // namespace strata::mesh
