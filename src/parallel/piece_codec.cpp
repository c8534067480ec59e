#include "parallel/piece_codec.hpp"

#include <cstring>
#include <string>

#include "core/error.hpp"

namespace strata::parallel {
namespace {

constexpr std::uint32_t kMagic = 0x53545043;  // "STPC"

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_raw(&value, sizeof(T));
  }
  void put_raw(const void* data, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    if (n) std::memcpy(bytes_.data() + at, data, n);
  }
  void put_string(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    put_raw(s.data(), s.size());
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    put_raw(v.data(), v.size() * sizeof(T));
  }
  // Element type, components, tuples, then the packed elements.
  void put_array(const DataArray& array) {
    put(static_cast<std::uint8_t>(array.dtype()));
    put(static_cast<std::int32_t>(array.components()));
    put(static_cast<std::uint64_t>(array.size()));
    array.visit([&](auto view) {
      using T = typename decltype(view)::value_type;
      if (view.contiguous())
        return put_raw(view.data(), view.size() * static_cast<std::size_t>(view.components()) * sizeof(T));
      for (std::size_t i = 0; i < view.size(); ++i)
        for (int c = 0; c < view.components(); ++c) put(static_cast<T>(view(i, c)));
    });
  }
  std::vector<std::byte> take() { return std::move(bytes_); }

 private:
  std::vector<std::byte> bytes_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value;
    get_raw(&value, sizeof(T));
    return value;
  }
  void get_raw(void* out, std::size_t n) {
    if (n > bytes_.size() - at_)
      fail("piece message: truncated ({} bytes, needed {} more at {})", bytes_.size(), n, at_);
    if (n) std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  std::uint64_t get_count(std::size_t element_size) {
    const auto n = get<std::uint64_t>();
    if (element_size && n > (bytes_.size() - at_) / element_size)
      fail("piece message: corrupt length {} at {}", n, at_);
    return n;
  }
  std::string get_string() {
    std::string s(get_count(1), '\0');
    get_raw(s.data(), s.size());
    return s;
  }
  template <class T>
  std::vector<T> get_vector() {
    std::vector<T> v(get_count(sizeof(T)));
    get_raw(v.data(), v.size() * sizeof(T));
    return v;
  }
  DataArray get_array() {
    const auto code = get<std::uint8_t>();
    if (code >= kDTypeCount) fail("piece message: unknown element type {}", code);
    const auto components = get<std::int32_t>();
    if (components < 1 || components > 1 << 20) fail("piece message: {} components", components);
    const auto tuples = get<std::uint64_t>();
    return dispatch_dtype(static_cast<DType>(code), [&](auto tag) {
      using T = decltype(tag);
      const std::uint64_t n = tuples * static_cast<std::uint64_t>(components);
      if (tuples > (bytes_.size() - at_) / sizeof(T) || n > (bytes_.size() - at_) / sizeof(T))
        fail("piece message: corrupt array of {} tuples at {}", tuples, at_);
      std::vector<T> values(n);
      get_raw(values.data(), n * sizeof(T));
      return DataArray::owned(std::move(values), components);
    });
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  std::span<const std::byte> bytes_;
  std::size_t at_ = 0;
};

}  // namespace

std::vector<std::byte> encode_piece(const LocalPiece& piece) {
  // Pieces come from assemble_cells, which makes the implicit grids (uniform, structured,
  // shell) explicit; anything else reaching here is a caller's mistake.
  const auto* mesh = std::get_if<mesh::UnstructuredMesh>(&piece.mesh.geometry());
  if (!mesh) fail("piece message: a piece must be an unstructured mesh, not {}", piece.mesh.kind_name());
  Writer w;
  w.put(kMagic);
  w.put_array(mesh->points());
  const auto single = mesh->single_shape();
  w.put(static_cast<std::uint8_t>(single ? 1 : 0));
  if (single) {
    w.put(static_cast<std::uint8_t>(*single));
  } else {
    w.put_array(mesh->shapes());
    w.put_array(mesh->offsets());
  }
  w.put_array(mesh->connectivity());
  const auto& fields = piece.mesh.fields().all();
  w.put(static_cast<std::uint64_t>(fields.size()));
  for (const mesh::Field& f : fields) {
    w.put_string(f.name);
    w.put(static_cast<std::uint8_t>(f.association));
    w.put_array(f.data);
  }
  w.put_vector(piece.global_cells);
  w.put_vector(piece.global_points);
  w.put_vector(piece.interface_faces);
  w.put_vector(piece.interface_points);
  return w.take();
}

LocalPiece decode_piece(std::span<const std::byte> bytes) {
  Reader r(bytes);
  if (r.get<std::uint32_t>() != kMagic) fail("piece message: bad magic number");
  DataArray points = r.get_array();
  const bool single = r.get<std::uint8_t>() != 0;
  LocalPiece piece;
  if (single) {
    const auto shape = static_cast<mesh::CellShape>(r.get<std::uint8_t>());
    DataArray connectivity = r.get_array();
    piece.mesh = mesh::Mesh(mesh::UnstructuredMesh(std::move(points), shape, std::move(connectivity)));
  } else {
    DataArray shapes = r.get_array();
    DataArray offsets = r.get_array();
    DataArray connectivity = r.get_array();
    piece.mesh = mesh::Mesh(
        mesh::UnstructuredMesh(std::move(points), std::move(shapes), std::move(offsets), std::move(connectivity)));
  }
  const std::uint64_t nfields = r.get_count(1);
  for (std::uint64_t k = 0; k < nfields; ++k) {
    mesh::Field f;
    f.name = r.get_string();
    const auto association = r.get<std::uint8_t>();
    if (association > 2) fail("piece message: field '{}' has association {}", f.name, association);
    f.association = static_cast<mesh::Association>(association);
    f.data = r.get_array();
    piece.mesh.add_field(std::move(f));
  }
  piece.global_cells = r.get_vector<std::int64_t>();
  piece.global_points = r.get_vector<std::int64_t>();
  piece.interface_faces = r.get_vector<std::uint8_t>();
  piece.interface_points = r.get_vector<std::uint8_t>();
  if (!r.done()) fail("piece message: {} bytes left over", bytes.size());
  return piece;
}

}  // namespace strata::parallel
