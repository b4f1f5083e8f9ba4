#include "dem/neighbor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace riprap::dem {

void CellGrid::build(const Particles& p, std::span<const std::uint32_t> members, double min_cell) {
  Vec3 hi = Vec3::Constant(-1e300);
  lo = Vec3::Constant(1e300);
  for (auto i : members) {
    lo = lo.cwiseMin(p.x[i]);
    hi = hi.cwiseMax(p.x[i]);
  }
  if (members.empty()) lo = hi = Vec3::Zero();
  h = min_cell;
  const double cap = 2.0 * static_cast<double>(members.size()) + 27.0;
  for (int guard = 0;; ++guard) {
    const Vec3 ext = (hi - lo) / h;
    const double cells =
        (std::floor(ext.x()) + 1) * (std::floor(ext.y()) + 1) * (std::floor(ext.z()) + 1);
    if (cells <= cap) break;
    h *= std::cbrt(cells / cap) * 1.01;
    if (guard > 100 || !std::isfinite(h))
      throw NumericalError("cell_grid", "neighbour search", "non-finite particle extent");
  }
  nx = static_cast<int>((hi.x() - lo.x()) / h) + 1;
  ny = static_cast<int>((hi.y() - lo.y()) / h) + 1;
  nz = static_cast<int>((hi.z() - lo.z()) / h) + 1;
  const std::size_t ncell = static_cast<std::size_t>(nx) * ny * nz;
  start.assign(ncell + 1, 0);
  cell_of.resize(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    const int c = cell_index(p.x[members[k]]);
    cell_of[k] = static_cast<std::uint32_t>(c);
    ++start[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  sorted.resize(members.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < members.size(); ++k) sorted[fill[cell_of[k]]++] = members[k];
}

int CellGrid::cell_index(const Vec3& x) const {
  const auto clampi = [](double v, int n) { return std::clamp(static_cast<int>(v), 0, n - 1); };
  const int cx = clampi((x.x() - lo.x()) / h, nx);
  const int cy = clampi((x.y() - lo.y()) / h, ny);
  const int cz = clampi((x.z() - lo.z()) / h, nz);
  return (cz * ny + cy) * nx + cx;
}

const ContactHistory* PairList::find(std::uint32_t i, std::uint32_t j) const {
  if (i >= used.size()) return nullptr;
  for (std::uint32_t k = offset[i]; k < row_end(i); ++k)
    if (partner[k] == j) return &history[k];
  return nullptr;
}

void PairList::rebuild(const Particles& p, std::span<const std::uint32_t> members, double r_max,
                       CellGrid& grid, std::span<const std::uint8_t> asleep,
                       std::vector<std::uint32_t>* lost) {
  const std::size_t n = p.size();
  grid.build(p, members, 2.0 * r_max + skin);
  std::vector<std::uint32_t> new_offset(n + 1, 0);
  std::vector<std::uint32_t> new_partner;
  std::vector<ContactHistory> new_history;
  new_partner.reserve(partner.size() + members.size());
  new_history.reserve(partner.size() + members.size());
  std::size_t row = 0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::uint32_t i = members[k];
    for (; row <= i; ++row) new_offset[row] = static_cast<std::uint32_t>(new_partner.size());
    const Vec3 xi = p.x[i];
    const double ri = p.radius[i] + skin;
    const bool si = !asleep.empty() && asleep[i] != 0;
    grid.for_each_near(static_cast<int>(grid.cell_of[k]), [&](std::uint32_t j) {
      if (j == i) return;
      const bool sj = !asleep.empty() && asleep[j] != 0;
      if (si == sj ? j < i : !sj) return;  // listed under the other stone
      const double cut = ri + p.radius[j];
      if ((xi - p.x[j]).squaredNorm() >= cut * cut) return;
      new_partner.push_back(j);
      const ContactHistory* old = find(i, j);
      if (old || asleep.empty()) {
        new_history.push_back(old ? *old : ContactHistory{});
        return;
      }
      // The owner changed ((j, i) becomes (i, j)): the history is stored from the owner's side
      // (shear displacement of i's contact point relative to j, rolling torque on i), so it
      // changes sign with the roles.
      old = find(j, i);
      ContactHistory h = old ? *old : ContactHistory{};
      h.shear = -h.shear;
      h.rolling = -h.rolling;
      h.force = -h.force;
      new_history.push_back(h);
    });
    // Sorted by partner (insertion sort: rows hold a dozen pairs).
    for (std::size_t a = new_offset[i] + 1; a < new_partner.size(); ++a)
      for (std::size_t b = a; b > new_offset[i] && new_partner[b - 1] > new_partner[b]; --b) {
        std::swap(new_partner[b - 1], new_partner[b]);
        std::swap(new_history[b - 1], new_history[b]);
      }
  }
  for (; row <= n; ++row) new_offset[row] = static_cast<std::uint32_t>(new_partner.size());
  if (lost && !asleep.empty()) {
    // A pair that held a sleeper (non-zero reference force) and is no longer listed: its other
    // stone left the set (deactivated). The sleeper has lost a support.
    const auto is_listed = [&](std::uint32_t a, std::uint32_t b) {
      for (std::uint32_t k = new_offset[a]; k < new_offset[a + 1]; ++k)
        if (new_partner[k] == b) return true;
      return false;
    };
    for (std::uint32_t a = 0; a < used.size() && a < n; ++a)
      for (std::uint32_t k = offset[a]; k < row_end(a); ++k) {
        const std::uint32_t b = partner[k];
        if (history[k].force.squaredNorm() == 0.0 || is_listed(a, b) || is_listed(b, a)) continue;
        if (asleep[a]) lost->push_back(a);
        if (asleep[b]) lost->push_back(b);
      }
  }
  offset.swap(new_offset);
  partner.swap(new_partner);
  history.swap(new_history);
  used.resize(n);
  for (std::size_t i = 0; i < n; ++i) used[i] = offset[i + 1] - offset[i];
  listed = partner.size();
  near_offset.clear();
  near.clear();
  x_build.resize(n);
  for (auto i : members) x_build[i] = p.x[i];
  built_for.assign(members.begin(), members.end());
  ++builds;
}

void PairList::grow(std::size_t n) {
  if (offset.size() < n + 1) offset.resize(n + 1, offset.empty() ? 0 : offset.back());
  if (used.size() < n) used.resize(n, 0);
  if (!near_offset.empty() && near_offset.size() < n + 1)
    near_offset.resize(n + 1, near_offset.back());
}

void PairList::pack() {
  const std::size_t n = used.size();
  std::vector<std::uint32_t> new_offset(n + 1, 0);
  std::vector<std::uint32_t> new_partner;
  std::vector<ContactHistory> new_history;
  new_partner.reserve(listed);
  new_history.reserve(listed);
  for (std::size_t i = 0; i < n; ++i) {
    new_offset[i] = static_cast<std::uint32_t>(new_partner.size());
    new_partner.insert(new_partner.end(), partner.begin() + offset[i],
                       partner.begin() + row_end(static_cast<std::uint32_t>(i)));
    new_history.insert(new_history.end(), history.begin() + offset[i],
                       history.begin() + row_end(static_cast<std::uint32_t>(i)));
  }
  new_offset[n] = static_cast<std::uint32_t>(new_partner.size());
  if (offset.size() > n + 1) new_offset.resize(offset.size(), new_offset[n]);
  offset.swap(new_offset);
  partner.swap(new_partner);
  history.swap(new_history);
  near_offset.clear();
  near.clear();
}

void PairList::reown(std::span<const std::uint32_t> changed, std::span<const std::uint8_t> asleep) {
  const std::size_t n = used.size();
  if (listed == 0 || asleep.empty()) return;
  if (near_offset.empty()) {
    // Re-lay the rows with room for every pair of the stone (its count in either row), and
    // list each stone's partners.
    std::vector<std::uint32_t> deg(n, 0);
    for (std::uint32_t a = 0; a < n; ++a)
      for (std::uint32_t k = offset[a]; k < row_end(a); ++k) {
        ++deg[a];
        ++deg[partner[k]];
      }
    near_offset.assign(n + 1, 0);
    for (std::size_t a = 0; a < n; ++a) near_offset[a + 1] = near_offset[a] + deg[a];
    near.resize(near_offset[n]);
    std::vector<std::uint32_t> fill(near_offset.begin(), near_offset.end() - 1);
    std::vector<std::uint32_t> new_partner(near_offset[n]);
    std::vector<ContactHistory> new_history(near_offset[n]);
    for (std::uint32_t a = 0; a < n; ++a) {
      const std::uint32_t at = near_offset[a];
      for (std::uint32_t k = offset[a], c = 0; k < row_end(a); ++k, ++c) {
        new_partner[at + c] = partner[k];
        new_history[at + c] = history[k];
        near[fill[a]++] = partner[k];
        near[fill[partner[k]]++] = a;
      }
    }
    for (std::size_t a = 0; a < n; ++a) offset[a] = near_offset[a];
    for (std::size_t a = n; a < offset.size(); ++a) offset[a] = near_offset[n];
    partner.swap(new_partner);
    history.swap(new_history);
  }
  const auto slot = [&](std::uint32_t a, std::uint32_t b) -> std::uint32_t {
    for (std::uint32_t k = offset[a]; k < row_end(a); ++k)
      if (partner[k] == b) return k;
    return UINT32_MAX;
  };
  for (const std::uint32_t i : changed) {
    if (i >= n) continue;
    for (std::uint32_t q = near_offset[i]; q < near_offset[i + 1]; ++q) {
      const std::uint32_t j = near[q];
      const bool si = asleep[i] != 0, sj = asleep[j] != 0;
      // The owner rebuild() gives the pair: the lower index, or the awake one of a mixed pair.
      const std::uint32_t owner = si == sj ? std::min(i, j) : (si ? j : i);
      const std::uint32_t other = owner == i ? j : i;
      if (slot(owner, other) != UINT32_MAX) continue;  // already there
      const std::uint32_t from = slot(other, owner);
      if (from == UINT32_MAX)
        throw NumericalError("pair_list", "dem::PairList::reown", "listed pair not found");
      ContactHistory h = history[from];
      h.shear = -h.shear;  // stored from the owner's side (see rebuild)
      h.rolling = -h.rolling;
      h.force = -h.force;
      const std::uint32_t end_o = row_end(other);
      std::copy(partner.begin() + from + 1, partner.begin() + end_o, partner.begin() + from);
      std::copy(history.begin() + from + 1, history.begin() + end_o, history.begin() + from);
      --used[other];
      std::uint32_t at = row_end(owner);
      if (at >= offset[owner + 1])
        throw NumericalError("pair_list", "dem::PairList::reown", "row full");
      for (; at > offset[owner] && partner[at - 1] > other; --at) {
        partner[at] = partner[at - 1];
        history[at] = history[at - 1];
      }
      partner[at] = other;
      history[at] = h;
      ++used[owner];
      ++moved;
    }
  }
}

bool PairList::needs_rebuild(const Particles& p, std::span<const std::uint32_t> members) const {
  const double lim = 0.25 * skin * skin;
  for (auto i : members)
    if ((p.x[i] - x_build[i]).squaredNorm() > lim) return true;
  return false;
}

void save(ArchiveWriter& ar, const CellGrid& g) {
  ar.begin("dem::CellGrid", 1);
  ar.put(g.lo);
  ar.put(g.h);
  ar.put(g.nx);
  ar.put(g.ny);
  ar.put(g.nz);
  ar.put(g.start);
  ar.put(g.sorted);
  ar.put(g.cell_of);
}

void restore(ArchiveReader& ar, CellGrid& g) {
  ar.begin("dem::CellGrid", 1);
  ar.get(g.lo);
  ar.get(g.h);
  ar.get(g.nx);
  ar.get(g.ny);
  ar.get(g.nz);
  ar.get(g.start);
  ar.get(g.sorted);
  ar.get(g.cell_of);
}

void save(ArchiveWriter& ar, const PairList& l) {
  if (!l.near_offset.empty()) {  // rows with room (reown): saved packed, as a rebuild leaves them
    PairList packed = l;
    packed.pack();
    save(ar, packed);
    return;
  }
  ar.begin("dem::PairList", 1);
  ar.put(l.offset);
  ar.put(l.partner);
  ar.put_structs("dem::ContactHistory", kContactHistoryLayout, l.history);
  ar.put(l.x_build);
  ar.put(l.built_for);
  ar.put(l.skin);
  ar.put(static_cast<std::uint64_t>(l.builds));
}

void restore(ArchiveReader& ar, PairList& l) {
  ar.begin("dem::PairList", 1);
  ar.get(l.offset);
  ar.get(l.partner);
  ar.get_structs("dem::ContactHistory", kContactHistoryLayout, l.history);
  ar.get(l.x_build);
  ar.get(l.built_for);
  ar.get(l.skin);
  l.builds = static_cast<std::size_t>(ar.get<std::uint64_t>());
  if (l.history.size() != l.partner.size())
    throw CheckpointError("checkpoint corrupt: pair list and histories of different lengths");
  if (!l.offset.empty() && l.offset.back() != l.partner.size())
    throw CheckpointError("checkpoint corrupt: pair list offsets do not match its length");
  l.used.resize(l.offset.empty() ? 0 : l.offset.size() - 1);
  for (std::size_t i = 0; i < l.used.size(); ++i) l.used[i] = l.offset[i + 1] - l.offset[i];
  l.listed = l.partner.size();
  l.near_offset.clear();
  l.near.clear();
}

}  // namespace riprap::dem
