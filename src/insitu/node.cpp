#include "insitu/node.hpp"

#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

namespace strata::insitu {
namespace {

// The names of a '/' path; empty ones are skipped, so "a//b" and a leading or trailing '/'
// name the same node as "a/b". (Not views::split: clang 14 cannot compile libstdc++ 12's.)
std::vector<std::string_view> path_names(std::string_view path) {
  std::vector<std::string_view> names;
  while (!path.empty()) {
    const std::size_t slash = path.find('/');
    if (slash != 0) names.push_back(path.substr(0, slash));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return names;
}

using Json = nlohmann::ordered_json;  // keeps the keys in the order the text has them

// Doubles hold every integer up to 2^53 exactly.
constexpr double kExactIntegerLimit = 9007199254740992.0;

std::string join_path(const std::string& parent, std::string_view name) {
  return parent.empty() ? std::string(name) : parent + "/" + std::string(name);
}

// Fills `node` from `value`; `path` is the node's path for messages.
void fill_from_json(const Json& value, Node& node, const std::string& path) {
  const std::string where = path.empty() ? "(root)" : path;
  switch (value.type()) {
    case Json::value_t::null:
      return;
    case Json::value_t::boolean:  // (as Conduit: "true" and "false", which readers accept)
      node.set(value.get<bool>() ? "true" : "false");
      return;
    case Json::value_t::string:
      node.set(value.get_ref<const std::string&>());
      return;
    case Json::value_t::number_integer:
      node.set(value.get<std::int64_t>());
      return;
    case Json::value_t::number_unsigned:
      node.set(value.get<std::uint64_t>());
      return;
    case Json::value_t::number_float:
      node.set(value.get<double>());
      return;
    case Json::value_t::object:  // ({} stays an empty node)
      for (const auto& item : value.items()) {
        const std::string& key = item.key();
        if (key.empty() || key.find('/') != std::string::npos)
          fail("{}: key '{}' cannot be a node name (names are non-empty and have no '/')", where, key);
        fill_from_json(item.value(), node[key], join_path(path, key));
      }
      return;
    case Json::value_t::array: {
      bool numbers = true;
      for (const Json& element : value) numbers = numbers && element.is_number();
      if (!numbers) {  // a list node: one child per element, in order
        node.set_list();
        for (std::size_t i = 0; i < value.size(); ++i)
          fill_from_json(value[i], node.append(), fmt::format("{}[{}]", path, i));
        return;
      }
      bool integers = true;
      for (std::size_t i = 0; i < value.size(); ++i) {
        const Json& element = value[i];
        if (element.is_number_unsigned() && element.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
          fail("{}: element {} of the list does not fit an int64", where, i);
        integers = integers && element.is_number_integer();
      }
      if (integers && !value.empty()) {
        std::vector<std::int64_t> values(value.size());
        for (std::size_t i = 0; i < value.size(); ++i) values[i] = value[i].get<std::int64_t>();
        node.set(std::move(values));
      } else {
        std::vector<double> values(value.size());
        for (std::size_t i = 0; i < value.size(); ++i) values[i] = value[i].get<double>();
        node.set(std::move(values));
      }
      return;
    }
    default:
      fail("{}: unsupported JSON value", where);
  }
}

Json to_json_value(const Node& node) {
  switch (node.kind()) {
    case Node::Kind::Empty:
      return nullptr;
    case Node::Kind::String:
      return node.as_string();
    case Node::Kind::Int64:
      return node.as_int64();
    case Node::Kind::Float64:
      return node.as_double();
    case Node::Kind::Array: {
      Json list = Json::array();
      const DataArray array = node.to_data_array();
      const bool integers = dtype_is_integer(array.dtype());
      for (std::size_t i = 0; i < array.size(); ++i) {
        if (integers)
          list.push_back(array.as_int64(i));
        else
          list.push_back(array.as_double(i));
      }
      return list;
    }
    case Node::Kind::List: {
      Json list = Json::array();
      for (const Node& child : node.children()) list.push_back(to_json_value(child));
      return list;
    }
    case Node::Kind::Object:
      break;
  }
  Json object = Json::object();
  for (const Node& child : node.children()) object[child.name()] = to_json_value(child);
  return object;
}

/// The first node below `node` (or `node` itself) whose name or string JSON cannot write
/// (not UTF-8); null when there is none.
const Node* first_not_utf8(const Node& node) {
  const auto writable = [](const std::string& text) {
    try {
      (void)Json(text).dump();
      return true;
    } catch (const Json::type_error&) {
      return false;
    }
  };
  if (!writable(node.name()) || (node.is_string() && !writable(node.as_string()))) return &node;
  for (const Node& child : node.children())
    if (const Node* found = first_not_utf8(child)) return found;
  return nullptr;
}

}  // namespace

Node::Node(const Node& other) { copy_contents(other); }

Node::Node(Node&& other) noexcept
    : kind_(other.kind_),
      string_(std::move(other.string_)),
      int64_(other.int64_),
      float64_(other.float64_),
      array_(std::move(other.array_)),
      children_(std::move(other.children_)) {
  other.kind_ = Kind::Empty;
  adopt_children();
}

Node& Node::operator=(const Node& other) {
  if (this != &other) {
    Node copy(other);  // (other may be a descendant of this node)
    *this = std::move(copy);
  }
  return *this;
}

Node& Node::operator=(Node&& other) noexcept {
  if (this == &other) return *this;
  // Detach other's contents first: other may live inside this node's own subtree.
  auto children = std::move(other.children_);
  auto array = std::move(other.array_);
  auto string = std::move(other.string_);
  kind_ = other.kind_;
  int64_ = other.int64_;
  float64_ = other.float64_;
  other.kind_ = Kind::Empty;
  array_ = std::move(array);
  string_ = std::move(string);
  children_ = std::move(children);
  adopt_children();
  return *this;
}

void Node::copy_contents(const Node& other) {
  kind_ = other.kind_;
  string_ = other.string_;
  int64_ = other.int64_;
  float64_ = other.float64_;
  array_ = other.array_;
  children_.clear();
  for (const auto& child : other.children_) {
    children_.push_back(std::make_unique<Node>(*child));
    children_.back()->name_ = child->name_;
  }
  adopt_children();
}

void Node::adopt_children() {
  for (auto& child : children_) child->parent_ = this;
}

std::string Node::path() const {
  if (parent_ == nullptr) return {};
  if (parent_->kind_ == Kind::List) {
    std::size_t index = 0;
    while (parent_->children_[index].get() != this) ++index;
    return fmt::format("{}[{}]", parent_->path(), index);
  }
  return join_path(parent_->path(), name_);
}

std::string Node::where() const {
  std::string p = path();
  return p.empty() ? "(root)" : p;
}

std::string_view Node::kind_name() const {
  static constexpr std::string_view names[] = {"empty", "object", "string", "int64", "float64", "array", "list"};
  return names[static_cast<int>(kind_)];
}

Node* Node::child(std::string_view name) const {
  for (const auto& c : children_)
    if (c->name_ == name) return c.get();
  return nullptr;
}

Node& Node::fetch(std::string_view path) {
  Node* node = this;
  for (const std::string_view name : path_names(path)) {
    if (node->kind_ == Kind::Empty) node->kind_ = Kind::Object;
    if (node->kind_ == Kind::List)
      node->fail_here("a list has no child named '{}' (a list's children have places, not names)", name);
    if (node->kind_ != Kind::Object) node->fail_here("a leaf ({}) has no child '{}'", node->kind_name(), name);
    Node* next = node->child(name);
    if (next == nullptr) {
      node->children_.push_back(std::make_unique<Node>());
      next = node->children_.back().get();
      next->name_ = std::string(name);
      next->parent_ = node;
    }
    node = next;
  }
  return *node;
}

Node& Node::append() {
  if (kind_ == Kind::Empty) kind_ = Kind::List;
  if (kind_ != Kind::List) fail_here("cannot append to {} (only to a list or an empty node)", kind_name());
  children_.push_back(std::make_unique<Node>());
  children_.back()->parent_ = this;
  return *children_.back();
}

void Node::set_list() { reset(Kind::List); }

const Node& Node::child_at(std::size_t index) const {
  if (index >= children_.size())
    fail_here("no child {} ({} has {} {})", index, kind_name(), children_.size(),
              children_.size() == 1 ? "child" : "children");
  return *children_[index];
}

Node& Node::child_at(std::size_t index) { return const_cast<Node&>(std::as_const(*this).child_at(index)); }

const Node* Node::find(std::string_view path) const {
  const Node* node = this;
  for (const std::string_view name : path_names(path)) {
    node = node->child(name);
    if (node == nullptr) return nullptr;
  }
  return node;
}

bool Node::remove(std::string_view path) {
  const auto slash = path.rfind('/');
  Node* parent = this;
  if (slash != std::string_view::npos) parent = const_cast<Node*>(find(path.substr(0, slash)));
  if (parent == nullptr) return false;
  const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
  if (name.empty()) return false;  // (a list's children have no names)
  for (auto it = parent->children_.begin(); it != parent->children_.end(); ++it)
    if ((*it)->name_ == name) {
      parent->children_.erase(it);
      return true;
    }
  return false;
}

void Node::reset(Kind kind) {
  kind_ = kind;
  string_.clear();
  array_ = {};
  children_.clear();
}

void Node::set(std::string_view value) {
  std::string copy(value);  // (value may live in this node's own subtree, which reset drops)
  reset(Kind::String);
  string_ = std::move(copy);
}

void Node::set_int64(std::int64_t value) {
  reset(Kind::Int64);
  int64_ = value;
}

void Node::set(double value) {
  reset(Kind::Float64);
  float64_ = value;
}

void Node::set_array(DType dtype, const std::byte* data, std::size_t count, std::size_t offset_bytes,
                     std::size_t stride_bytes, std::shared_ptr<const void> owner) {
  if (data == nullptr && count > 0) fail_here("null pointer for an array of {} elements", count);
  if (stride_bytes < dtype_size(dtype))
    fail_here("stride of {} bytes is less than one {} element", stride_bytes, dtype_name(dtype));
  reset(Kind::Array);
  array_.dtype = dtype;
  array_.base = data == nullptr ? nullptr : data + offset_bytes;
  array_.count = count;
  array_.stride = static_cast<std::ptrdiff_t>(stride_bytes);
  array_.owner = std::move(owner);
}

const std::string& Node::as_string() const {
  if (kind_ != Kind::String) fail_here("expected a string, got {}", kind_name());
  return string_;
}

std::int64_t Node::as_int64() const {
  if (kind_ == Kind::Int64) return int64_;
  if (kind_ == Kind::Float64) {
    if (std::floor(float64_) == float64_ && std::fabs(float64_) < 9.2e18) return static_cast<std::int64_t>(float64_);
    fail_here("expected an integer, got {}", float64_);
  }
  fail_here("expected an integer, got {}", kind_name());
}

double Node::as_double() const {
  if (kind_ == Kind::Float64) return float64_;
  if (kind_ == Kind::Int64) {
    if (std::fabs(static_cast<double>(int64_)) <= kExactIntegerLimit) return static_cast<double>(int64_);
    fail_here("{} has no exact double", int64_);
  }
  fail_here("expected a number, got {}", kind_name());
}

DType Node::dtype() const {
  if (kind_ != Kind::Array) fail_here("expected an array, got {}", kind_name());
  return array_.dtype;
}

std::size_t Node::array_size() const {
  if (kind_ != Kind::Array) fail_here("expected an array, got {}", kind_name());
  return array_.count;
}

std::ptrdiff_t Node::stride_bytes() const {
  if (kind_ != Kind::Array) fail_here("expected an array, got {}", kind_name());
  return array_.stride;
}

DataArray Node::to_data_array() const {
  if (kind_ != Kind::Array) fail_here("expected an array, got {}", kind_name());
  return dispatch_dtype(array_.dtype, [&](auto tag) {
    using T = decltype(tag);
    const auto view = ArrayView<T>::strided(reinterpret_cast<const T*>(array_.base), array_.count, 1, array_.stride);
    return DataArray(view, array_.owner);
  });
}

Node Node::parse_json(std::string_view text) {
  Json document;
  try {
    document = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    fail("JSON: {}", e.what());
  }
  Node root;
  fill_from_json(document, root, "");
  return root;
}

std::string Node::to_json(int indent) const {
  try {
    return to_json_value(*this).dump(indent);
  } catch (const Json::type_error& e) {  // a name or string that is not UTF-8
    const Node* bad = first_not_utf8(*this);
    fail("{}: cannot be written as JSON: {}", bad != nullptr ? bad->where() : where(), e.what());
  }
}

}  // namespace strata::insitu
