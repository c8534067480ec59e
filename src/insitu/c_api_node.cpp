// The C API's node and Blueprint functions (include/strata/strata.h) over insitu::Node and
// verify_blueprint. Each entry point checks its C arguments, then does what the Node method of
// the same name does, inside the one guard (c_api.hpp) that turns exceptions into status.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <string_view>

#include "core/dtype.hpp"
#include "core/error.hpp"
#include "insitu/blueprint.hpp"
#include "insitu/c_api.hpp"
#include "insitu/node.hpp"

namespace strata::insitu::c_api {
namespace {

/// The node at `path` below `handle`, created when missing.
Node& path_of(strata_node* handle, const char* path) {
  Node& root = node_of(handle);
  require(path, "path");
  return root.fetch(path);
}

/// The existing node at `path` below `handle`; strata::Error "<path>: missing" otherwise.
const Node& existing_path_of(const strata_node* handle, const char* path) {
  const Node& root = node_of(handle);
  require(path, "path");
  const Node* node = root.find(path);
  if (node == nullptr) fail("{}: missing", path);
  return *node;
}

/// The external setters: arguments checked before the path is created.
template <NodeElement T>
void set_external_at(strata_node* handle, const char* path, const T* data, std::size_t count, std::size_t offset,
                     std::size_t stride) {
  node_of(handle);
  require(path, "path");
  if (data == nullptr && count > 0) throw InvalidArgument(fmt::format("{}: data is NULL for {} elements", path, count));
  if (stride != 0 && stride < sizeof(T))
    throw InvalidArgument(fmt::format("{}: a stride of {} bytes is less than one {} element ({} bytes)", path, stride,
                                      dtype_name(dtype_v<T>), sizeof(T)));
  path_of(handle, path).set_external(data, count, offset, stride);
}

/// A copy of `text` in memory from malloc, for the caller to free().
char* malloc_copy(const std::string& text) {
  auto* copy = static_cast<char*>(std::malloc(text.size() + 1));
  if (copy == nullptr) throw std::bad_alloc();
  std::memcpy(copy, text.c_str(), text.size() + 1);
  return copy;
}

}  // namespace

// The entry points are defined in this namespace, so that they see its helpers without a
// using-directive (which a unity build would carry into the next file); a function with C
// linkage is the same function whichever namespace declares it.
extern "C" {

strata_node* strata_node_create(void) {
  return guard_value(__func__, static_cast<strata_node*>(nullptr), [] { return handle_of(new Node()); });
}

void strata_node_destroy(strata_node* node) {
  guard(__func__, [&] { delete reinterpret_cast<Node*>(node); });
}

int strata_node_parse_json(strata_node* node, const char* json_text) {
  return guard(__func__, [&] {
    Node& target = node_of(node);
    require(json_text, "json_text");
    target = Node::parse_json(json_text);  // (parsed first: on an error the node is unchanged)
  });
}

int strata_node_set_path_char8_str(strata_node* node, const char* path, const char* value) {
  return guard(__func__, [&] {
    node_of(node);
    require(path, "path");
    require(value, "value");
    path_of(node, path).set(std::string_view(value));
  });
}

int strata_node_set_path_int32(strata_node* node, const char* path, int32_t value) {
  return guard(__func__, [&] { path_of(node, path).set(value); });
}

int strata_node_set_path_int64(strata_node* node, const char* path, int64_t value) {
  return guard(__func__, [&] { path_of(node, path).set(value); });
}

int strata_node_set_path_float64(strata_node* node, const char* path, double value) {
  return guard(__func__, [&] { path_of(node, path).set(value); });
}

int strata_node_set_path_external_float64_ptr_detailed(strata_node* node, const char* path, double* data, size_t count,
                                                       size_t offset, size_t stride) {
  return guard(__func__, [&] { set_external_at<double>(node, path, data, count, offset, stride); });
}

int strata_node_set_path_external_float32_ptr_detailed(strata_node* node, const char* path, float* data, size_t count,
                                                       size_t offset, size_t stride) {
  return guard(__func__, [&] { set_external_at<float>(node, path, data, count, offset, stride); });
}

int strata_node_set_path_external_int32_ptr_detailed(strata_node* node, const char* path, int32_t* data, size_t count,
                                                     size_t offset, size_t stride) {
  return guard(__func__, [&] { set_external_at<std::int32_t>(node, path, data, count, offset, stride); });
}

int strata_node_set_path_external_int64_ptr_detailed(strata_node* node, const char* path, int64_t* data, size_t count,
                                                     size_t offset, size_t stride) {
  return guard(__func__, [&] { set_external_at<std::int64_t>(node, path, data, count, offset, stride); });
}

strata_node* strata_node_append(strata_node* node) {
  return guard_value(__func__, static_cast<strata_node*>(nullptr), [&] { return handle_of(&node_of(node).append()); });
}

strata_node* strata_node_fetch(strata_node* node, const char* path) {
  return guard_value(__func__, static_cast<strata_node*>(nullptr), [&] { return handle_of(&path_of(node, path)); });
}

size_t strata_node_number_of_children(const strata_node* node) {
  return guard_value(__func__, std::size_t{0}, [&] { return node_of(node).child_count(); });
}

strata_node* strata_node_child(strata_node* node, size_t index) {
  return guard_value(__func__, static_cast<strata_node*>(nullptr),
                     [&] { return handle_of(&node_of(node).child_at(index)); });
}

int strata_node_has_path(const strata_node* node, const char* path) {
  return guard_value(__func__, 0, [&] {
    const Node& root = node_of(node);
    require(path, "path");
    return root.has(path) ? 1 : 0;
  });
}

int strata_node_remove_path(strata_node* node, const char* path) {
  return guard(__func__, [&] {
    Node& root = node_of(node);
    require(path, "path");
    root.remove(path);
  });
}

int strata_node_fetch_path_as_int64(const strata_node* node, const char* path, int64_t* value) {
  return guard(__func__, [&] {
    const Node& leaf = existing_path_of(node, path);
    require(value, "value");
    *value = leaf.as_int64();
  });
}

int strata_node_fetch_path_as_float64(const strata_node* node, const char* path, double* value) {
  return guard(__func__, [&] {
    const Node& leaf = existing_path_of(node, path);
    require(value, "value");
    *value = leaf.as_double();
  });
}

const char* strata_node_fetch_path_as_char8_str(const strata_node* node, const char* path) {
  return guard_value(__func__, static_cast<const char*>(nullptr),
                     [&] { return existing_path_of(node, path).as_string().c_str(); });
}

char* strata_node_to_json(const strata_node* node, int indent) {
  return guard_value(__func__, static_cast<char*>(nullptr), [&] { return malloc_copy(node_of(node).to_json(indent)); });
}

int strata_node_print(const strata_node* node) {
  return guard(__func__, [&] {
    const std::string json = node_of(node).to_json(2);
    if (std::printf("%s\n", json.c_str()) < 0 || std::fflush(stdout) != 0) fail("writing to stdout failed");
  });
}

int strata_blueprint_verify(const strata_node* mesh, const char* topology) {
  return guard(__func__, [&] {
    const Node& root = node_of(mesh, "mesh");
    std::string report;
    if (!verify_blueprint(root, report, topology != nullptr ? std::string_view(topology) : std::string_view()))
      throw Error(report);
  });
}

int strata_blueprint_verify_info(const strata_node* mesh, const char* topology, strata_node* info) {
  return guard(__func__, [&] {
    const Node& root = node_of(mesh, "mesh");
    Node& out = node_of(info, "info");
    std::string report;
    const bool valid =
        verify_blueprint(root, report, topology != nullptr ? std::string_view(topology) : std::string_view());
    Node result;
    result["valid"] = valid ? 1 : 0;
    result["message"] = report;
    out = std::move(result);
  });
}

}  // extern "C"

}  // namespace strata::insitu::c_api
