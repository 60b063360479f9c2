#pragma once
// Stable cluster identities (and so colours) across the frames of a movie.
//
// Rule (docs/video.md "Cluster colours"): each cluster of the new frame inherits the
// identity that holds the most of its grains in the previous frame, so
//  - a cluster that grows (grains join it) keeps its identity;
//  - a merged cluster takes the identity of its larger part (ties: the older identity,
//    i.e. the smaller number);
//  - when a cluster splits, its largest fragment keeps the identity, the others get new ones.
// Conflicts are settled greedily by overlap (largest first), then older identity, then
// lower cluster index: the result depends only on the inputs. Pure C++, no GL.
//
// Colours through short openings (color_slots): a contact that opens for fewer than
// kSplitGraceFrames frames changes no colour. A fragment split off a coloured cluster is
// drawn in that cluster's colour for its first kSplitGraceFrames frames, and a cluster
// that falls to one grain keeps its colour as long; only a fragment still apart after that
// gets a colour of its own (or, a single grain, the monomer grey).

#include <array>
#include <cstdint>
#include <vector>

namespace mg::video {

// Frames a split-off fragment (or a cluster fallen to one grain) keeps its former colour.
inline constexpr int kSplitGraceFrames = 3;

class ClusterTracker {
 public:
  // `cluster_of_grain[g]` is grain g's cluster index in this frame (0..n_clusters-1,
  // e.g. analysis::Analysis::cluster). Returns the identity of each cluster index.
  // A change in the number of grains starts afresh.
  std::vector<int> update(const std::vector<int>& cluster_of_grain);

  // Identity per grain after the last update().
  const std::vector<int>& grain_identity() const { return grain_identity_; }
  int identities_issued() const { return next_identity_; }

  // Palette slot per grain after the last update(), for a palette of `n_slots` colours
  // (render::RenderOptions::color_slot): -1 for monomers; a cluster of two or more grains
  // gets a slot when it first forms and keeps it with its identity. A new cluster takes
  // a slot none of its `neighbours` holds (render::free_slot: per cluster index of the
  // last update, e.g. render::cluster_neighbours; empty = none known), among those the
  // least used by the clusters present (ties: the lowest).
  std::vector<int> color_slots(int n_slots, const std::vector<std::vector<int>>& neighbours = {});

 private:
  std::vector<int> grain_identity_;
  std::vector<int> cluster_identity_, cluster_size_;  // of the last update, per cluster index
  std::vector<int> slot_of_identity_;                  // -1 = none yet
  int slots_palette_ = 0;                              // n_slots the slots were chosen for
  int next_identity_ = 0;
  long long frame_ = 0;                                // updates so far
  std::vector<int> parent_of_identity_;                // the identity it split from; -1: none
  std::vector<long long> born_of_identity_;            // the frame it was issued in
  std::vector<long long> last_multi_of_identity_;      // the last frame its cluster had 2+ grains
};

// A colour per identity: hues spread by the golden angle so that consecutive identities
// differ strongly; saturated and bright enough to read on a dark arena. RGB in [0, 1].
std::array<float, 3> identity_colour(int identity);

}  // namespace mg::video
