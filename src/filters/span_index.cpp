#include "filters/span_index.hpp"

namespace strata::filters {
namespace {

constexpr std::size_t kBuildChunk = std::size_t{1} << 14;  // cells per build task

// The field as the trees read it: Float32 and Float64 arrays in place, others converted
// once to Float64 (component 0).
DataArray readable_values(const DataArray& data, int& component) {
  if (data.dtype() == DType::Float32 || data.dtype() == DType::Float64) return data;
  std::vector<double> converted(data.size());
  const int c = component;
  data.visit([&](auto view) {
    for_each(IndexRange{0, converted.size()}, [&](std::size_t i) { converted[i] = static_cast<double>(view(i, c)); });
  });
  component = 0;
  return DataArray::owned(std::move(converted));
}

// The ranges of the cells that can be active (min < max), in cell order, computed in
// parallel chunks. Sets values.exact to whether every rounded range is exact.
std::vector<SpanEntry> collect_entries(SpanValues& values) {
  const std::size_t n = values.mesh->cell_count();
  const std::size_t chunks = (n + kBuildChunk - 1) / kBuildChunk;
  std::vector<SpanEntry> entries(n);
  std::vector<std::size_t> kept(chunks);
  std::vector<char> exact(chunks);
  with_cell_spans(values, [&](const auto& spans) {
    for_each_task(chunks, [&](std::size_t k) {
      const std::size_t begin = k * kBuildChunk, end = std::min(n, begin + kBuildChunk);
      std::size_t out = begin;
      bool all_exact = true;
      for (std::size_t c = begin; c < end; ++c) {
        const Span s = spans(c);
        if (!(s.lo < s.hi)) continue;  // flat or NaN: never active
        const FloatSpan f = round_outwards(s);
        all_exact &= f.lo == s.lo && f.hi == s.hi;
        entries[out++] = {static_cast<std::uint32_t>(c), f};
      }
      kept[k] = out - begin;
      exact[k] = all_exact;
    });
  });
  // Close the gaps left by cells that can never be active (none for most fields).
  std::size_t total = 0;
  for (std::size_t k = 0; k < chunks; ++k) {
    const std::size_t begin = k * kBuildChunk;
    if (begin != total) std::copy(entries.begin() + begin, entries.begin() + begin + kept[k], entries.begin() + total);
    total += kept[k];
  }
  entries.resize(total);
  values.exact = std::all_of(exact.begin(), exact.end(), [](char e) { return e != 0; });
  return entries;
}

}  // namespace

std::string_view span_index_kind_name(SpanIndexKind kind) { return kSpanIndexKindNames.name(kind); }

std::optional<SpanIndexKind> span_index_kind_from_name(std::string_view name) { return kSpanIndexKindNames.find(name); }

SpanIndex SpanIndex::build(const mesh::Mesh& mesh, const std::string& field, SpanIndexKind kind, bool cache_min_max,
                           int component) {
  const mesh::Field& f = mesh.fields().get(field);
  if (f.association != mesh::Association::Point)
    fail("span index: '{}' is a {} field; the index needs a point field", f.name, association_name(f.association));
  if (component < 0 || component >= f.data.components())
    fail("span index: field '{}' has {} components, no component {}", f.name, f.data.components(), component);
  if (mesh.cell_count() >= 0xffffffffull) fail("span index: {} cells exceed 32-bit ids", mesh.cell_count());

  SpanIndex index;
  index.kind_ = kind;
  index.field_ = field;
  index.component_ = component;
  index.cache_ = cache_min_max;
  index.cell_count_ = mesh.cell_count();
  index.point_count_ = mesh.point_count();
  index.mesh_ = &mesh;
  index.field_address_ = f.data.layout().base[0];
  int read_component = component;
  index.values_.values = readable_values(f.data, read_component);
  index.values_.component = read_component;
  index.values_.mesh = &mesh;
  if (index.values_.values.layout().base[0] != index.field_address_)
    index.converted_bytes_ = index.values_.values.size() * sizeof(double);

  std::vector<SpanEntry> entries = collect_entries(index.values_);
  index.indexed_ = entries.size();
  if (kind == SpanIndexKind::KdTree)
    index.kd_ = build_kd_tree(entries, cache_min_max);
  else
    index.interval_ = build_interval_tree(entries, cache_min_max);
  return index;
}

std::size_t SpanIndex::search(double value, ActiveBits* bits, QueryStats* stats) const {
  QueryStats local;
  QueryStats& s = stats ? *stats : local;
  if (kind_ == SpanIndexKind::KdTree) return search_kd_tree(kd_, values_, value, bits, s);
  return search_interval_tree(interval_, values_, value, bits, s);
}

std::size_t SpanIndex::count(double value, QueryStats* stats) const { return search(value, nullptr, stats); }

std::size_t SpanIndex::count(std::span<const double> values, QueryStats* stats) const {
  if (values.size() == 1) return count(values[0], stats);
  ActiveBits bits(cell_count_);
  for (double v : values) search(v, &bits, stats);
  return bits.count();
}

void SpanIndex::query(double value, std::vector<std::uint32_t>& out, QueryStats* stats) const {
  query(std::span<const double>(&value, 1), out, stats);
}

void SpanIndex::query(std::span<const double> values, std::vector<std::uint32_t>& out, QueryStats* stats) const {
  ActiveBits bits(cell_count_);
  for (double v : values) search(v, &bits, stats);
  bits.append_to(out);
}

std::size_t SpanIndex::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(kd_.order) + bytes(kd_.spans) + bytes(interval_.nodes) + bytes(interval_.by_lo) +
         bytes(interval_.by_hi) + bytes(interval_.lo) + bytes(interval_.hi) + converted_bytes_;
}

void SpanIndex::check_matches(const mesh::Mesh& mesh, std::string_view field, int component) const {
  if (field != field_ || component != component_)
    fail("the span index was built for field '{}' (component {}), not for '{}' (component {})", field_, component_,
         field, component);
  if (mesh.cell_count() != cell_count_ || mesh.point_count() != point_count_)
    fail("the span index was built for a mesh of {} cells and {} points, not {} cells and {} points", cell_count_,
         point_count_, mesh.cell_count(), mesh.point_count());
  const mesh::Field* f = mesh.fields().find(field, mesh::Association::Point);
  if (!f || f->data.layout().base[0] != field_address_)
    fail("the span index was built for another array of field '{}' (another mesh or an earlier step): rebuild it",
         field_);
}

}  // namespace strata::filters
