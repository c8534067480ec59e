// Node: a small Conduit-like tree, the form in which a solver describes what it publishes.
//
// A node is empty, an object (named children, kept in insertion order), a list (unnamed
// children in order, as Conduit's list nodes: Ascent's action lists are lists of objects) or a
// leaf holding one of: a string, an int64, a float64, an array. Arrays are either
//  - external: the caller's memory (set_external), described by element type (Float32,
//    Float64, Int32, Int64), base pointer, count, byte offset and byte stride (0 = packed);
//    never copied, never owned: the caller keeps it alive as long as anything views it;
//  - owned: a std::vector the node holds (set(std::vector<T>), or a JSON list), shared by
//    every copy of the node and by every DataArray made from it (to_data_array).
// Paths join names with '/': root["coordsets/coords/values/x"] creates the intermediate
// objects on the way; paths name object children only (a list's children are reached with
// append(), children() and child_at()). A path shown in a message writes a list child's place
// as [i]: "actions[1]/scenes/s1/plots/p1/type". Errors throw strata::Error with a message that
// starts with the path of the node concerned ("state/cycle: expected an integer, got string").
//
// Copying a node copies the tree (deeply) but not external arrays (the copy views the same
// memory) nor owned ones (the copy shares them; arrays are immutable once set).
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/data_array.hpp"
#include "core/dtype.hpp"

namespace strata::insitu {

/// The element types a node's array may have.
template <class T>
concept NodeElement =
    std::same_as<T, float> || std::same_as<T, double> || std::same_as<T, std::int32_t> || std::same_as<T, std::int64_t>;

class Node {
 public:
  enum class Kind : std::uint8_t { Empty, Object, String, Int64, Float64, Array, List };

  Node() = default;
  Node(const Node& other);
  Node(Node&& other) noexcept;
  /// Assignment replaces the contents; the node keeps its own name and place in its tree.
  Node& operator=(const Node& other);
  Node& operator=(Node&& other) noexcept;
  ~Node() = default;

  /// Sets a leaf value: `node["state/cycle"] = 42;`, `node["type"] = "explicit";`.
  template <class T>
  requires(!std::same_as<std::remove_cvref_t<T>, Node>) Node& operator=(T&& value) {
    set(std::forward<T>(value));
    return *this;
  }

  // --- Paths --------------------------------------------------------------------------
  /// The descendant at `path`, created (empty, with objects on the way) when missing.
  /// Throws when the way passes through a leaf.
  Node& fetch(std::string_view path);
  Node& operator[](std::string_view path) { return fetch(path); }
  /// The descendant at `path`, or null when there is none.
  const Node* find(std::string_view path) const;
  bool has(std::string_view path) const { return find(path) != nullptr; }
  /// Removes the child (or descendant) at `path`; false when there was none.
  bool remove(std::string_view path);

  /// Appends an empty child to a list (an empty node becomes an empty list first) and
  /// returns it; throws for any other kind. References to earlier children stay valid.
  Node& append();
  /// Makes this an empty list (dropping what it held).
  void set_list();

  /// This node's name in its parent ("" for a root and for a list's children).
  const std::string& name() const { return name_; }
  /// The names from the root down to this node, joined by '/', a list child's place written
  /// as [i] ("actions[1]/scenes"); "" for a root.
  std::string path() const;

  // --- Setting ------------------------------------------------------------------------
  void set(std::string_view value);
  void set(const char* value) { set(std::string_view(value)); }
  void set(const std::string& value) { set(std::string_view(value)); }
  template <std::integral T>
  requires(!std::same_as<T, bool>) void set(T value) {
    if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t))
      if (value > static_cast<T>(INT64_MAX)) fail_here("{} does not fit an int64", value);
    set_int64(static_cast<std::int64_t>(value));
  }
  void set(double value);
  /// Owned array: the node takes the vector.
  template <NodeElement T>
  void set(std::vector<T> values);

  /// External array: `count` elements of the caller's memory, the first at
  /// (const std::byte*)data + offset_bytes, each `stride_bytes` after the previous one
  /// (0: packed, sizeof(T)). Never copied; the caller keeps the memory alive.
  template <NodeElement T>
  void set_external(const T* data, std::size_t count, std::size_t offset_bytes = 0, std::size_t stride_bytes = 0) {
    set_array(dtype_v<T>, reinterpret_cast<const std::byte*>(data), count, offset_bytes,
              stride_bytes == 0 ? sizeof(T) : stride_bytes, {});
  }
  template <NodeElement T>
  void set_external(const std::vector<T>& values) {
    set_external(values.data(), values.size());
  }

  // --- Reading ------------------------------------------------------------------------
  Kind kind() const { return kind_; }
  /// "empty", "object", "string", "int64", "float64", "array" or "list" (for messages).
  std::string_view kind_name() const;
  bool is_empty() const { return kind_ == Kind::Empty; }
  bool is_object() const { return kind_ == Kind::Object; }
  bool is_string() const { return kind_ == Kind::String; }
  bool is_int64() const { return kind_ == Kind::Int64; }
  bool is_double() const { return kind_ == Kind::Float64; }
  bool is_number() const { return is_int64() || is_double(); }
  bool is_array() const { return kind_ == Kind::Array; }
  bool is_list() const { return kind_ == Kind::List; }

  /// The children of an object or a list, in order, as `const Node&` (nothing for a leaf).
  /// (A small range of its own: clang 14 cannot compile libstdc++ 12's views::transform.)
  class Children {
   public:
    class iterator {
     public:
      explicit iterator(std::vector<std::unique_ptr<Node>>::const_iterator at) : at_(at) {}
      const Node& operator*() const { return **at_; }
      iterator& operator++() {
        ++at_;
        return *this;
      }
      bool operator==(const iterator&) const = default;

     private:
      std::vector<std::unique_ptr<Node>>::const_iterator at_;
    };
    explicit Children(const std::vector<std::unique_ptr<Node>>& list) : list_(list) {}
    iterator begin() const { return iterator(list_.begin()); }
    iterator end() const { return iterator(list_.end()); }

   private:
    const std::vector<std::unique_ptr<Node>>& list_;
  };
  Children children() const { return Children(children_); }
  std::size_t child_count() const { return children_.size(); }
  /// The child at `index` (of an object or a list); throws, naming the path, when out of range.
  const Node& child_at(std::size_t index) const;
  Node& child_at(std::size_t index);

  /// The string of a string leaf; throws for any other kind.
  const std::string& as_string() const;
  /// An int64 leaf, or a float64 one holding an integer that fits; throws otherwise.
  std::int64_t as_int64() const;
  /// A float64 leaf, or an int64 one that a double holds exactly (|v| <= 2^53).
  double as_double() const;

  /// Array leaves: element type, element count, bytes between elements, whether owned.
  DType dtype() const;
  std::size_t array_size() const;
  std::ptrdiff_t stride_bytes() const;
  bool owns_array() const { return is_array() && array_.owner != nullptr; }

  /// The array as a one-component DataArray over the leaf's memory (no copy): a strided
  /// view of external memory, or a view of the owned vector that keeps it alive.
  DataArray to_data_array() const;

  // --- JSON ---------------------------------------------------------------------------
  /// Parses JSON: objects become objects (key order kept), strings strings, integers int64,
  /// other numbers float64, null and {} an empty node, booleans the strings "true" and
  /// "false" (as Conduit does, so readers accept both `true` and `"true"`). A list of numbers
  /// becomes an owned array, of int64 when every element is an integer and of float64
  /// otherwise (an empty list: an empty float64 array); a list holding anything else
  /// (objects, strings, lists, booleans, a mix) becomes a list node. Errors name the path
  /// ("fields/a/values: element 1 of the list does not fit an int64").
  static Node parse_json(std::string_view text);
  /// The tree as JSON (arrays and lists as JSON lists); `indent` < 0 writes one line. A name
  /// or string that is not UTF-8 throws strata::Error naming its path.
  std::string to_json(int indent = 2) const;

 private:
  struct Array {
    DType dtype = DType::Float64;
    const std::byte* base = nullptr;  ///< first element
    std::size_t count = 0;
    std::ptrdiff_t stride = 0;
    std::shared_ptr<const void> owner;  ///< set for owned arrays
  };

  void set_int64(std::int64_t value);
  void set_array(DType dtype, const std::byte* data, std::size_t count, std::size_t offset_bytes,
                 std::size_t stride_bytes, std::shared_ptr<const void> owner);
  /// Resets to `kind` (dropping children and values) before a set.
  void reset(Kind kind);
  void copy_contents(const Node& other);
  void adopt_children();
  Node* child(std::string_view name) const;
  /// The path for messages: path(), or "(root)" for a root.
  std::string where() const;

  template <class... Args>
  [[noreturn]] void fail_here(fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: {}", where(), fmt::format(format, std::forward<Args>(args)...));
  }

  Kind kind_ = Kind::Empty;
  std::string name_;
  Node* parent_ = nullptr;
  std::string string_;
  std::int64_t int64_ = 0;
  double float64_ = 0;
  Array array_;
  std::vector<std::unique_ptr<Node>> children_;
};

template <NodeElement T>
void Node::set(std::vector<T> values) {
  auto holder = std::make_shared<std::vector<T>>(std::move(values));
  const auto* data = reinterpret_cast<const std::byte*>(holder->data());
  set_array(dtype_v<T>, data, holder->size(), 0, sizeof(T), std::shared_ptr<const void>(holder, holder.get()));
}

}  // namespace strata::insitu
