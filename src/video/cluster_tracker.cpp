#include "video/cluster_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "render/cluster_coloring.hpp"

namespace mg::video {

std::vector<int> ClusterTracker::update(const std::vector<int>& cluster_of_grain) {
  const int n = static_cast<int>(cluster_of_grain.size());
  int n_clusters = 0;
  for (int c : cluster_of_grain) n_clusters = std::max(n_clusters, c + 1);
  if (static_cast<int>(grain_identity_.size()) != n) grain_identity_.assign(n, -1);  // a new start: no parents

  // overlap[c][identity] = grains of cluster c that carried `identity` last frame.
  std::vector<std::map<int, int>> overlap(n_clusters);
  for (int g = 0; g < n; ++g)
    if (grain_identity_[g] >= 0) ++overlap[cluster_of_grain[g]][grain_identity_[g]];

  struct Claim {
    int count, identity, cluster;
  };
  std::vector<Claim> claims;
  for (int c = 0; c < n_clusters; ++c)
    for (const auto& [identity, count] : overlap[c]) claims.push_back({count, identity, c});
  std::sort(claims.begin(), claims.end(), [](const Claim& a, const Claim& b) {
    return std::tie(b.count, a.identity, a.cluster) < std::tie(a.count, b.identity, b.cluster);
  });

  std::vector<int> identity_of(n_clusters, -1);
  std::vector<char> taken(next_identity_, 0);
  for (const Claim& k : claims) {
    if (identity_of[k.cluster] >= 0 || taken[k.identity]) continue;
    identity_of[k.cluster] = k.identity;
    taken[k.identity] = 1;
  }
  ++frame_;
  for (int c = 0; c < n_clusters; ++c) {
    if (identity_of[c] >= 0) continue;
    // A new identity; its parent is the identity most of its grains carried (taken by a
    // larger fragment: a split), none for grains seen for the first time.
    int parent = -1, most = 0;
    for (const auto& [identity, count] : overlap[c])
      if (count > most) parent = identity, most = count;
    identity_of[c] = next_identity_++;
    parent_of_identity_.push_back(parent);
    born_of_identity_.push_back(frame_);
    last_multi_of_identity_.push_back(-1);
  }

  for (int g = 0; g < n; ++g) grain_identity_[g] = identity_of[cluster_of_grain[g]];
  cluster_identity_ = identity_of;
  cluster_size_.assign(n_clusters, 0);
  for (int c : cluster_of_grain) ++cluster_size_[c];
  return identity_of;
}

std::vector<int> ClusterTracker::color_slots(int n_slots, const std::vector<std::vector<int>>& neighbours) {
  if (n_slots < 1) n_slots = 1;
  if (n_slots != slots_palette_) slot_of_identity_.clear();  // another palette: start over
  slots_palette_ = n_slots;
  if (static_cast<int>(slot_of_identity_.size()) < next_identity_)
    slot_of_identity_.resize(next_identity_, -1);
  const int n_clusters = static_cast<int>(cluster_identity_.size());
  std::vector<int> use(n_slots, 0);
  for (int c = 0; c < n_clusters; ++c) {
    const int slot = slot_of_identity_[cluster_identity_[c]];
    if (cluster_size_[c] >= 2 && slot >= 0) ++use[slot];
  }
  // The slot a fragment split off a coloured cluster borrows during its grace (-1: none);
  // such a fragment gets no slot of its own until the grace is over.
  const auto borrowed = [&](int id) {
    const auto i = static_cast<std::size_t>(id);
    const int parent = parent_of_identity_[i];
    return parent >= 0 && frame_ - born_of_identity_[i] < kSplitGraceFrames ? slot_of_identity_[parent] : -1;
  };
  // New clusters in order of identity (older first), so the choice does not depend on
  // the cluster numbering of the analysis.
  std::vector<int> fresh;
  for (int c = 0; c < n_clusters; ++c) {
    const int id = cluster_identity_[c];
    if (cluster_size_[c] >= 2 && slot_of_identity_[id] < 0 && borrowed(id) < 0) fresh.push_back(c);
  }
  std::sort(fresh.begin(), fresh.end(),
            [&](int a, int b) { return cluster_identity_[a] < cluster_identity_[b]; });
  for (int c : fresh) {
    std::vector<int> around;
    if (static_cast<std::size_t>(c) < neighbours.size())
      for (int m : neighbours[static_cast<std::size_t>(c)])
        if (m >= 0 && m < n_clusters) around.push_back(slot_of_identity_[cluster_identity_[m]]);
    const int slot = render::free_slot(around, n_slots, use);
    slot_of_identity_[cluster_identity_[c]] = slot;
    ++use[slot];
  }
  // What each cluster shows: its own slot when it has two grains or more; within the grace
  // after a split, its parent's slot (a fragment not yet given one of its own) or, fallen
  // to one grain, its former slot; otherwise a monomer's grey (-1).
  std::vector<int> shown_of_identity(next_identity_, -1);
  for (int c = 0; c < n_clusters; ++c) {
    const int id = cluster_identity_[c];
    long long& last_multi = last_multi_of_identity_[static_cast<std::size_t>(id)];
    if (cluster_size_[c] >= 2) last_multi = frame_;
    const bool own = slot_of_identity_[id] >= 0 &&
                     (cluster_size_[c] >= 2 || (last_multi >= 0 && frame_ - last_multi <= kSplitGraceFrames));
    shown_of_identity[id] = own ? slot_of_identity_[id] : borrowed(id);
  }
  std::vector<int> per_grain(grain_identity_.size(), -1);
  for (std::size_t g = 0; g < grain_identity_.size(); ++g) per_grain[g] = shown_of_identity[grain_identity_[g]];
  return per_grain;
}

std::array<float, 3> identity_colour(int identity) {
  const double golden = 0.6180339887498949;
  const double h = std::fmod(0.07 + identity * golden, 1.0) * 6.0;  // hue sector in [0, 6)
  const double s = identity % 2 ? 0.55 : 0.75, v = identity % 3 == 1 ? 0.80 : 0.95;
  const int sector = static_cast<int>(h);
  const double f = h - sector;
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (sector) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
}

}  // namespace mg::video
