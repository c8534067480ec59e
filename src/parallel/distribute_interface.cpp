#include "parallel/distribute_interface.hpp"

#include <algorithm>
#include <array>
#include <numeric>

#include "mesh/topology.hpp"

namespace strata::parallel {
namespace {

using Key = std::array<std::int64_t, 4>;  // a face's global point ids, sorted, padded with -1

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

template <class T>
std::vector<std::byte> bytes_of(const std::vector<T>& v) {
  const auto s = as_bytes_of(v);
  return {s.begin(), s.end()};
}

}  // namespace

int home_rank(std::uint64_t key, int ranks) { return static_cast<int>(mix(key) % static_cast<std::uint64_t>(ranks)); }

std::vector<std::uint8_t> match_shared_points(const Communicator& comm,
                                              const std::vector<std::int64_t>& global_points) {
  const int p = comm.size();
  std::vector<std::uint8_t> shared(global_points.size(), 0);
  if (p == 1) return shared;
  // Ask: every point's id goes to its home, in local order per home.
  std::vector<std::vector<std::int64_t>> ask(static_cast<std::size_t>(p));
  std::vector<int> home(global_points.size());
  for (std::size_t i = 0; i < global_points.size(); ++i) {
    home[i] = home_rank(static_cast<std::uint64_t>(global_points[i]), p);
    ask[static_cast<std::size_t>(home[i])].push_back(global_points[i]);
  }
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) out[r] = bytes_of(ask[r]);
  const auto in = comm.alltoall(out);
  // Home: an id held by two or more ranks is shared; each asker gets one flag per id.
  struct Held {
    std::int64_t id;
    std::int32_t rank;
  };
  std::vector<std::vector<std::int64_t>> asked(static_cast<std::size_t>(p));
  std::vector<Held> all;
  for (int r = 0; r < p; ++r) {
    asked[r] = from_bytes<std::int64_t>(in[r]);
    for (std::int64_t id : asked[r]) all.push_back({id, r});
  }
  std::sort(all.begin(), all.end(), [](const Held& a, const Held& b) { return a.id < b.id; });
  std::vector<std::int64_t> shared_ids;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    bool several = false;
    while (j < all.size() && all[j].id == all[i].id) several |= all[j].rank != all[i].rank, ++j;
    if (several) shared_ids.push_back(all[i].id);
    i = j;
  }
  for (int r = 0; r < p; ++r) {
    std::vector<std::uint8_t> flags(asked[r].size());
    for (std::size_t k = 0; k < flags.size(); ++k)
      flags[k] = std::binary_search(shared_ids.begin(), shared_ids.end(), asked[r][k]) ? 1 : 0;
    out[r] = bytes_of(flags);
  }
  const auto answers = comm.alltoall(out);
  std::vector<std::size_t> cursor(static_cast<std::size_t>(p), 0);
  for (std::size_t i = 0; i < global_points.size(); ++i) {
    const auto r = static_cast<std::size_t>(home[i]);
    shared[i] = static_cast<std::uint8_t>(answers[r][cursor[r]++]);
  }
  return shared;
}

std::vector<SharedFace> match_shared_faces(const Communicator& comm, const LocalPiece& piece) {
  const int p = comm.size();
  if (p == 1) return {};
  // Candidates: locally exposed faces whose points all lie on the interface.
  struct Candidate {
    mesh::CellFace face;
    Key key;
  };
  std::vector<Candidate> candidates;
  mesh::visit_cells(piece.mesh, [&](const auto& source) {
    mesh::CellIds ids;
    for (const mesh::CellFace& f : mesh::exposed_faces(piece.mesh)) {
      source.get(f.cell, ids);
      const mesh::ShapeInfo& info = mesh::shape_info(ids.shape);
      const bool edge = info.dimension == 2;
      const int n = edge ? 2 : info.faces[f.local].count;
      Key key{-1, -1, -1, -1};
      bool on_interface = true;
      for (int k = 0; k < n; ++k) {
        const auto local = ids.ids[edge ? info.edges[f.local][k] : info.faces[f.local].vertices[k]];
        on_interface &= piece.interface_points[static_cast<std::size_t>(local)] != 0;
        key[k] = piece.global_points[static_cast<std::size_t>(local)];
      }
      if (!on_interface) continue;
      std::sort(key.begin(), key.begin() + n);
      candidates.push_back({f, key});
    }
  });
  // Ask: (key, local cell) to the key's home.
  struct Ask {
    Key key;
    std::int64_t cell;
  };
  auto key_home = [p](const Key& k) {
    std::uint64_t h = 0;
    for (std::int64_t v : k) h = mix(h ^ static_cast<std::uint64_t>(v));
    return home_rank(h, p);
  };
  std::vector<std::vector<Ask>> ask(static_cast<std::size_t>(p));
  std::vector<int> home(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    home[i] = key_home(candidates[i].key);
    ask[static_cast<std::size_t>(home[i])].push_back({candidates[i].key, candidates[i].face.cell});
  }
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) out[r] = bytes_of(ask[r]);
  const auto in = comm.alltoall(out);
  // Home: a key asked by two ranks is a shared face; each side learns the other's cell.
  struct Held {
    Key key;
    std::int32_t rank;
    std::int64_t cell;
    std::size_t slot;  // position in the asker's list
  };
  std::vector<Held> all;
  std::vector<std::size_t> asked(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) {
    const auto list = from_bytes<Ask>(in[r]);
    asked[r] = list.size();
    for (std::size_t k = 0; k < list.size(); ++k) all.push_back({list[k].key, r, list[k].cell, k});
  }
  std::sort(all.begin(), all.end(),
            [](const Held& a, const Held& b) { return a.key != b.key ? a.key < b.key : a.rank < b.rank; });
  struct Answer {
    std::int64_t partner_rank;  // -1: not shared
    std::int64_t partner_cell;
  };
  std::vector<std::vector<Answer>> answer(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) answer[r].assign(asked[r], Answer{-1, -1});
  for (std::size_t i = 0; i + 1 < all.size(); ++i) {
    if (all[i].key != all[i + 1].key || all[i].rank == all[i + 1].rank) continue;
    answer[all[i].rank][all[i].slot] = {all[i + 1].rank, all[i + 1].cell};
    answer[all[i + 1].rank][all[i + 1].slot] = {all[i].rank, all[i].cell};
  }
  for (int r = 0; r < p; ++r) out[r] = bytes_of(answer[r]);
  const auto replies = comm.alltoall(out);
  std::vector<std::vector<Answer>> got(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) got[r] = from_bytes<Answer>(replies[r]);
  std::vector<std::size_t> cursor(static_cast<std::size_t>(p), 0);
  std::vector<SharedFace> shared;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto r = static_cast<std::size_t>(home[i]);
    const Answer a = got[r][cursor[r]++];
    if (a.partner_rank >= 0)
      shared.push_back({candidates[i].face.cell, candidates[i].face.local, static_cast<std::int32_t>(a.partner_rank),
                        a.partner_cell});
  }
  return shared;
}

}  // namespace strata::parallel
