#include "parallel/distribute.hpp"

#include <algorithm>
#include <bit>
#include <numeric>

#include "core/error.hpp"
#include "filters/surface_output.hpp"
#include "mesh/topology.hpp"
#include "parallel/distribute_assemble.hpp"
#include "parallel/distribute_interface.hpp"
#include "parallel/piece_codec.hpp"

namespace strata::parallel {
namespace {

using detail::assemble_cells;
using detail::copy_fields;
using detail::select_points;

void check_partition(const mesh::Mesh& global, const Partition& partition) {
  if (partition.part.size() != global.cell_count())
    fail("distribute: partition of {} cells for a mesh of {} cells", partition.part.size(), global.cell_count());
  if (partition.parts < 1) fail("distribute: partition into {} parts", partition.parts);
  for (std::size_t c = 0; c < partition.part.size(); ++c)
    if (partition.part[c] < 0 || partition.part[c] >= partition.parts)
      fail("distribute: cell {} assigned to part {} of {}", c, partition.part[c], partition.parts);
}

}  // namespace

namespace {

// The pieces of every part, or of part `only` alone (the others left empty).
std::vector<LocalPiece> build_pieces(const mesh::Mesh& global, const Partition& partition, int only) {
  const std::size_t ncells = global.cell_count(), npoints = global.point_count();
  const auto parts = static_cast<std::size_t>(partition.parts);
  const auto& part = partition.part;
  // Faces between parts: bits on both cells.
  std::vector<std::uint8_t> face_bits(ncells, 0);
  if (parts > 1 && global.dimension() >= 2) {
    const mesh::FaceTopology faces = mesh::unique_faces(global);
    for (std::size_t f = 0; f < faces.size(); ++f) {
      if (faces.is_boundary(f)) continue;
      const auto [a, b] = faces.cells[f];
      if (part[a] == part[b]) continue;
      face_bits[a] |= static_cast<std::uint8_t>(1u << faces.local_faces[f][0]);
      face_bits[b] |= static_cast<std::uint8_t>(1u << faces.local_faces[f][1]);
    }
  }
  // Points used by cells of two or more parts; cells listed by part, ascending.
  std::vector<std::int32_t> first_part(npoints, -1);
  std::vector<std::uint8_t> shared(npoints, 0);
  std::vector<std::vector<std::int64_t>> cells(parts);
  mesh::visit_cells(global, [&](const auto& s) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < ncells; ++c) {
      if (only < 0 || part[c] == only) cells[static_cast<std::size_t>(part[c])].push_back(static_cast<std::int64_t>(c));
      s.get(c, ids);
      for (int k = 0; k < ids.count; ++k) {
        auto& first = first_part[static_cast<std::size_t>(ids.ids[k])];
        if (first < 0)
          first = part[c];
        else if (first != part[c])
          shared[static_cast<std::size_t>(ids.ids[k])] = 1;
      }
    }
  });
  std::vector<LocalPiece> pieces(parts);
  std::vector<std::int32_t> local(npoints, -1);  // global point -> local, reset after each part
  for (std::size_t q = 0; q < parts; ++q) {
    if (only >= 0 && q != static_cast<std::size_t>(only)) continue;
    LocalPiece& piece = pieces[q];
    piece.global_cells = std::move(cells[q]);
    // The piece's points, ascending.
    mesh::visit_cells(global, [&](const auto& s) {
      mesh::CellIds ids;
      for (std::int64_t c : piece.global_cells) {
        s.get(static_cast<std::size_t>(c), ids);
        for (int k = 0; k < ids.count; ++k) {
          auto& slot = local[static_cast<std::size_t>(ids.ids[k])];
          if (slot < 0) slot = 0, piece.global_points.push_back(ids.ids[k]);
        }
      }
    });
    std::sort(piece.global_points.begin(), piece.global_points.end());
    for (std::size_t i = 0; i < piece.global_points.size(); ++i)
      local[static_cast<std::size_t>(piece.global_points[i])] = static_cast<std::int32_t>(i);
    piece.mesh = assemble_cells(
        global, piece.global_cells, [&](std::int64_t g) { return local[static_cast<std::size_t>(g)]; },
        select_points(global, piece.global_points));
    copy_fields(global, piece.global_points, piece.global_cells, piece.mesh);
    piece.interface_faces.resize(piece.global_cells.size());
    for (std::size_t i = 0; i < piece.global_cells.size(); ++i)
      piece.interface_faces[i] = face_bits[static_cast<std::size_t>(piece.global_cells[i])];
    piece.interface_points.resize(piece.global_points.size());
    for (std::size_t i = 0; i < piece.global_points.size(); ++i) {
      piece.interface_points[i] = shared[static_cast<std::size_t>(piece.global_points[i])];
      local[static_cast<std::size_t>(piece.global_points[i])] = -1;
    }
  }
  return pieces;
}

}  // namespace

std::vector<LocalPiece> extract_pieces(const mesh::Mesh& global, const Partition& partition) {
  check_partition(global, partition);
  return build_pieces(global, partition, -1);
}

LocalPiece extract_piece(const mesh::Mesh& global, const Partition& partition, int part) {
  check_partition(global, partition);
  if (part < 0 || part >= partition.parts) fail("distribute: part {} of a partition into {}", part, partition.parts);
  auto pieces = build_pieces(global, partition, part);
  return std::move(pieces[static_cast<std::size_t>(part)]);
}

LocalPiece scatter_mesh(const Communicator& comm, const mesh::Mesh* global, const Partition* partition) {
  const int p = comm.size();
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  LocalPiece mine;
  collectively(comm, [&] {
    if (!comm.is_root()) return;
    if (!global || !partition) fail("scatter: the root needs the mesh and its partition");
    if (partition->parts != p) fail("scatter: a partition into {} parts for {} ranks", partition->parts, p);
    auto pieces = extract_pieces(*global, *partition);
    for (int r = 1; r < p; ++r) {
      out[static_cast<std::size_t>(r)] = encode_piece(pieces[static_cast<std::size_t>(r)]);
      pieces[static_cast<std::size_t>(r)] = LocalPiece{};  // the root holds one encoded copy at a time
    }
    mine = std::move(pieces[0]);
  });
  if (p == 1) return mine;
  const auto in = comm.alltoall(out);
  return collectively(comm, [&] { return comm.is_root() ? std::move(mine) : decode_piece(in[0]); });
}

void find_interfaces(const Communicator& comm, LocalPiece& piece) {
  piece.interface_points = match_shared_points(comm, piece.global_points);
  piece.interface_faces.assign(piece.global_cells.size(), 0);
  for (const SharedFace& f : match_shared_faces(comm, piece))
    piece.interface_faces[f.cell] |= static_cast<std::uint8_t>(1u << f.local);
}

namespace {

/// The points of `local` identified across ranks by their exact coordinates (points at
/// the same position are one global point, numbered in order of the lowest rank that has it).
struct PointIdentity {
  std::vector<std::int64_t> merged;     ///< point -> its first coincident point on this rank
  std::vector<std::int64_t> unique_of;  ///< representative point -> index in rep (else -1)
  std::vector<std::int64_t> rep;        ///< one point per distinct position, in order of first occurrence
  std::vector<std::int64_t> gid;        ///< per rep: the global id
  std::vector<std::uint8_t> shared;     ///< per rep: whether another rank has the position too
  std::int64_t cell_offset = 0;         ///< the global id of this rank's first cell
  /// The index in rep of point q.
  std::size_t of(std::int64_t q) const {
    return static_cast<std::size_t>(unique_of[static_cast<std::size_t>(merged[static_cast<std::size_t>(q)])]);
  }
};

PointIdentity identify_points(const Communicator& comm, const mesh::Mesh& local) {
  const int p = comm.size();
  const std::size_t npoints = local.point_count(), ncells = local.cell_count();
  // Local coordinates, and the points merged where they coincide exactly: `rep` lists one
  // original point per distinct position (its first), in order of first occurrence.
  std::vector<Vec3d> xyz(npoints);
  mesh::visit_cells(local, [&](const auto& s) {
    for (std::size_t i = 0; i < npoints; ++i) xyz[i] = s.point(static_cast<std::int64_t>(i));
  });
  auto bits = [&](std::size_t i) {
    return std::array<std::uint64_t, 3>{std::bit_cast<std::uint64_t>(xyz[i].x + 0.0),
                                        std::bit_cast<std::uint64_t>(xyz[i].y + 0.0),
                                        std::bit_cast<std::uint64_t>(xyz[i].z + 0.0)};  // + 0.0: -0 and 0 alike
  };
  std::vector<std::int64_t> order(npoints);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
    const auto ka = bits(static_cast<std::size_t>(a)), kb = bits(static_cast<std::size_t>(b));
    return ka != kb ? ka < kb : a < b;
  });
  PointIdentity id;
  auto& merged = id.merged;
  merged.resize(npoints);  // original point -> its first coincident point
  for (std::size_t i = 0; i < npoints; ++i) {
    const auto at = static_cast<std::size_t>(order[i]);
    merged[at] = i > 0 && bits(at) == bits(static_cast<std::size_t>(order[i - 1]))
                     ? merged[static_cast<std::size_t>(order[i - 1])]
                     : order[i];
  }
  auto& rep = id.rep;
  auto& unique_of = id.unique_of;
  unique_of.assign(npoints, -1);
  for (std::size_t i = 0; i < npoints; ++i)
    if (merged[i] == static_cast<std::int64_t>(i))
      unique_of[i] = static_cast<std::int64_t>(rep.size()), rep.push_back(static_cast<std::int64_t>(i));

  auto& gid = id.gid;
  gid.resize(rep.size());
  auto& shared = id.shared;
  shared.assign(rep.size(), 0);
  std::vector<std::int64_t> rank_counts(static_cast<std::size_t>(p), 0);
  rank_counts[static_cast<std::size_t>(comm.rank())] = static_cast<std::int64_t>(ncells);
  comm.allreduce(rank_counts, ReduceOp::Sum);
  id.cell_offset = std::accumulate(rank_counts.begin(), rank_counts.begin() + comm.rank(), std::int64_t{0});
  if (p == 1) {
    std::iota(gid.begin(), gid.end(), 0);
  } else {
    // Round 1: every distinct position to its home, which answers each asker with the
    // lowest rank that has it (the owner) and whether several ranks do.
    using Xyz = std::array<std::uint64_t, 3>;
    auto home_of = [&](const Xyz& k) { return home_rank(k[0] * 0x100000001b3ull ^ k[1] * 0x9e3779b1ull ^ k[2], p); };
    std::vector<std::vector<Xyz>> ask(static_cast<std::size_t>(p));
    std::vector<int> home(rep.size());
    for (std::size_t u = 0; u < rep.size(); ++u) {
      const Xyz k = bits(static_cast<std::size_t>(rep[u]));
      home[u] = home_of(k);
      ask[static_cast<std::size_t>(home[u])].push_back(k);
    }
    std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
    auto pack = [](const auto& v) {
      const auto s = as_bytes_of(v);
      return std::vector<std::byte>(s.begin(), s.end());
    };
    for (int r = 0; r < p; ++r) out[r] = pack(ask[r]);
    auto in = comm.alltoall(out);
    struct Held {
      Xyz key;
      std::int32_t rank;
      std::size_t slot;
    };
    std::vector<Held> all;
    std::vector<std::vector<std::int64_t>> reply(static_cast<std::size_t>(p));
    for (int r = 0; r < p; ++r) {
      const auto list = from_bytes<Xyz>(in[r]);
      reply[r].resize(list.size());
      for (std::size_t k = 0; k < list.size(); ++k) all.push_back({list[k], r, k});
    }
    std::sort(all.begin(), all.end(),
              [](const Held& a, const Held& b) { return a.key != b.key ? a.key < b.key : a.rank < b.rank; });
    std::vector<std::size_t> group(all.size());  // first entry of each entry's group (the owner's)
    for (std::size_t i = 0; i < all.size(); ++i) group[i] = i > 0 && all[i].key == all[i - 1].key ? group[i - 1] : i;
    std::vector<std::uint8_t> several(all.size(), 0);
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i].rank != all[group[i]].rank) several[group[i]] = 1;
    for (std::size_t i = 0; i < all.size(); ++i)
      reply[all[i].rank][all[i].slot] = all[group[i]].rank * 2 + several[group[i]];
    for (int r = 0; r < p; ++r) out[r] = pack(reply[r]);
    auto answers = comm.alltoall(out);
    std::vector<std::vector<std::int64_t>> got(static_cast<std::size_t>(p));
    for (int r = 0; r < p; ++r) got[r] = from_bytes<std::int64_t>(answers[r]);
    // Owners number their points in order of first occurrence after the lower ranks'.
    std::vector<std::size_t> cursor(static_cast<std::size_t>(p), 0);
    std::vector<std::int32_t> owner(rep.size());
    std::int64_t owned = 0;
    for (std::size_t u = 0; u < rep.size(); ++u) {
      const auto r = static_cast<std::size_t>(home[u]);
      const std::int64_t a = got[r][cursor[r]++];
      owner[u] = static_cast<std::int32_t>(a / 2);
      shared[u] = static_cast<std::uint8_t>(a % 2);
      owned += owner[u] == comm.rank();
    }
    std::vector<std::int64_t> owned_counts(static_cast<std::size_t>(p), 0);
    owned_counts[static_cast<std::size_t>(comm.rank())] = owned;
    comm.allreduce(owned_counts, ReduceOp::Sum);
    std::int64_t next = std::accumulate(owned_counts.begin(), owned_counts.begin() + comm.rank(), std::int64_t{0});
    for (std::size_t u = 0; u < rep.size(); ++u) gid[u] = owner[u] == comm.rank() ? next++ : -1;
    // Round 2: owners tell the homes their ids (-1 from the others, in the same order as
    // round 1), and the homes pass them on to every rank that has the point.
    std::vector<std::vector<std::int64_t>> tell(static_cast<std::size_t>(p));
    for (std::size_t u = 0; u < rep.size(); ++u) tell[static_cast<std::size_t>(home[u])].push_back(gid[u]);
    for (int r = 0; r < p; ++r) out[r] = pack(tell[r]);
    in = comm.alltoall(out);
    std::vector<std::vector<std::int64_t>> told(static_cast<std::size_t>(p));
    for (int r = 0; r < p; ++r) told[r] = from_bytes<std::int64_t>(in[r]);
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Held& o = all[group[i]];
      reply[all[i].rank][all[i].slot] = told[o.rank][o.slot];
    }
    for (int r = 0; r < p; ++r) out[r] = pack(reply[r]);
    answers = comm.alltoall(out);
    for (int r = 0; r < p; ++r) got[r] = from_bytes<std::int64_t>(answers[r]);
    std::fill(cursor.begin(), cursor.end(), 0);
    for (std::size_t u = 0; u < rep.size(); ++u) {
      const auto r = static_cast<std::size_t>(home[u]);
      gid[u] = got[r][cursor[r]++];
    }
  }
  return id;
}

}  // namespace

LocalPiece adopt_local_cells(const Communicator& comm, mesh::Mesh local) {
  const std::size_t ncells = local.cell_count();
  const PointIdentity id = identify_points(comm, local);
  const auto& rep = id.rep;
  const auto& gid = id.gid;
  const auto& shared = id.shared;
  // The piece: distinct points sorted by global id, cells as they were.
  std::vector<std::size_t> by_gid(rep.size());
  std::iota(by_gid.begin(), by_gid.end(), 0);
  std::sort(by_gid.begin(), by_gid.end(), [&](std::size_t a, std::size_t b) { return gid[a] < gid[b]; });
  std::vector<std::int32_t> position(rep.size());
  LocalPiece piece;
  std::vector<std::int64_t> source_points(rep.size());
  piece.global_points.resize(rep.size());
  piece.interface_points.resize(rep.size());
  for (std::size_t i = 0; i < by_gid.size(); ++i) {
    position[by_gid[i]] = static_cast<std::int32_t>(i);
    source_points[i] = rep[by_gid[i]];
    piece.global_points[i] = gid[by_gid[i]];
    piece.interface_points[i] = shared[by_gid[i]];
  }
  std::vector<std::int64_t> all_cells(ncells);
  std::iota(all_cells.begin(), all_cells.end(), 0);
  piece.mesh = assemble_cells(
      local, all_cells, [&](std::int64_t q) { return position[id.of(q)]; }, select_points(local, source_points));
  copy_fields(local, source_points, all_cells, piece.mesh);
  piece.global_cells.resize(ncells);
  std::iota(piece.global_cells.begin(), piece.global_cells.end(), id.cell_offset);
  piece.interface_faces.assign(ncells, 0);
  for (const SharedFace& f : match_shared_faces(comm, piece))
    piece.interface_faces[f.cell] |= static_cast<std::uint8_t>(1u << f.local);
  return piece;
}

LocalPiece identify_in_place(const Communicator& comm, mesh::Mesh local) {
  const PointIdentity id = identify_points(comm, local);
  LocalPiece piece;
  const std::size_t npoints = local.point_count(), ncells = local.cell_count();
  piece.global_points.resize(npoints);
  piece.interface_points.resize(npoints);
  for (std::size_t q = 0; q < npoints; ++q) {
    piece.global_points[q] = id.gid[id.of(static_cast<std::int64_t>(q))];
    piece.interface_points[q] = id.shared[id.of(static_cast<std::int64_t>(q))];
  }
  piece.global_cells.resize(ncells);
  std::iota(piece.global_cells.begin(), piece.global_cells.end(), id.cell_offset);
  piece.mesh = std::move(local);
  piece.interface_faces.assign(ncells, 0);
  for (const SharedFace& f : match_shared_faces(comm, piece))
    piece.interface_faces[f.cell] |= static_cast<std::uint8_t>(1u << f.local);
  return piece;
}

}  // namespace strata::parallel
