// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in branch_points.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/branch_points.h>

#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <Eigen/Dense>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

class Fold_repair
{
public:
  static constexpr int max_rings = 6;
  static constexpr std::size_t max_region_faces = 4000;
  static constexpr int max_chord_depth = 12;
  static constexpr int max_pinch_rounds = 8;

  Fold_repair(Refined_map& map, const std::vector<int>* input_face) : map_(map), input_face_(input_face) {}

  Fold_repair_result run()
  {
    Fold_repair_result result;
    // The clusters are found again after each disk is mapped again: a disk
    // grown around one cluster may have swallowed another.
    std::set<std::vector<int> > skipped;
    for(std::size_t round = 0;; ++round)
    {
      std::size_t folded = 0;
      std::vector<char> folds;
      const std::vector<std::vector<int> > clusters = folded_clusters(folded, folds);
      if(round == 0)
        result.folded_faces = folded;
      std::size_t c = 0;
      while(c < clusters.size() && skipped.count(clusters[c]))
        ++c;
      if(c == clusters.size())
        return result;
      std::vector<int> region = clusters[c];
      std::string why;
      const std::size_t windings = result.region_windings.size();
      // A cluster without a fold (a zero of higher order at a vertex) is
      // only mapped again where that gives simple zeros.
      if(round > 4 * (result.folded_faces + 4) || !repair(region, !folds[c], result.region_windings, why))
      {
        if(folds[c])
        {
          const int face = map_.parent(clusters[c].front());
          result.failure = "the map folds near input face " +
                           std::to_string(input_face_ ? (*input_face_)[std::size_t(face)] : face) +
                           ", and no disk of faces around it (up to " + std::to_string(max_rings) +
                           " rings) can be mapped again without a fold: " + why;
          return result;
        }
        skipped.insert(clusters[c]);
      }
      result.regions += result.region_windings.size() > windings ? 1 : 0;
    }
  }

private:
  // A disk of faces of a patch being mapped again: the faces labelled
  // `label`, their border loop (vertices counterclockwise around the disk)
  // and the loop's images.
  struct Disk
  {
    int label = 0;
    std::vector<int> loop;
    std::vector<Complex> polygon;
    std::vector<char> on_mesh_border; // per loop edge (loop[i], loop[i + 1])
  };

  // The faces that are not positive, grouped: two share a group when their
  // closed stars (the faces around their vertices) overlap. Returns the
  // union of the closed stars of each group, faces sorted, and whether each
  // holds a fold (`folds`). Once there is no fold, the groups are instead
  // the faces around the interior vertices where the map turns three times
  // or more (a zero of higher order, or two simple zeros of the form in one
  // vertex's faces).
  std::vector<std::vector<int> > folded_clusters(std::size_t& folded, std::vector<char>& folds) const
  {
    std::vector<int> bad;
    std::vector<char> is_bad(map_.number_of_faces(), 0);
    for(std::size_t f = 0; f < map_.number_of_faces(); ++f)
      if(!map_.is_positive(int(f)))
      {
        bad.push_back(int(f));
        is_bad[f] = 1;
      }
    folded = bad.size();
    std::vector<std::vector<int> > stars;
    for(int f : bad)
    {
      std::vector<int> star(1, f);
      grow(star);
      stars.push_back(star);
    }
    std::vector<int> corners;
    for(std::size_t v = 0; v < map_.number_of_vertices() && bad.empty(); ++v)
    {
      if(map_.vertex_out(int(v)) == no_index)
        continue;
      map_.corners_around(int(v), corners);
      double angle = 0.;
      bool closed_positive = !corners.empty();
      for(int h : corners)
      {
        closed_positive = closed_positive && !is_bad[std::size_t(Indexed_mesh::face_of(h))] &&
                          map_.twin(Indexed_mesh::prev(h)) != no_index;
        angle += std::arg((map_.uv(Indexed_mesh::prev(h)) - map_.uv(h)) / (map_.uv(Indexed_mesh::next(h)) - map_.uv(h)));
      }
      if(closed_positive && std::lround(angle / (2. * 3.14159265358979323846)) >= 3)
      {
        std::vector<int> star;
        for(int h : corners)
          star.push_back(Indexed_mesh::face_of(h));
        std::sort(star.begin(), star.end());
        stars.push_back(star);
      }
    }
    std::vector<int> group(stars.size());
    std::iota(group.begin(), group.end(), 0);
    auto find = [&](int i) {
      while(group[std::size_t(i)] != i)
        i = group[std::size_t(i)] = group[std::size_t(group[std::size_t(i)])];
      return i;
    };
    std::vector<std::pair<int, int> > owner; // (face, star)
    for(std::size_t i = 0; i < stars.size(); ++i)
      for(int f : stars[i])
        owner.emplace_back(f, int(i));
    std::sort(owner.begin(), owner.end());
    for(std::size_t i = 1; i < owner.size(); ++i)
      if(owner[i].first == owner[i - 1].first)
        group[std::size_t(find(owner[i].second))] = find(owner[i - 1].second);
    std::vector<std::vector<int> > clusters;
    std::vector<int> cluster_of(stars.size(), no_index);
    for(std::size_t i = 0; i < stars.size(); ++i)
    {
      const int root = find(int(i));
      if(cluster_of[std::size_t(root)] == no_index)
      {
        cluster_of[std::size_t(root)] = int(clusters.size());
        clusters.emplace_back();
      }
      const std::size_t k = std::size_t(cluster_of[std::size_t(root)]);
      clusters[k].insert(clusters[k].end(), stars[i].begin(), stars[i].end());
      folds.resize(clusters.size(), 0);
      folds[k] = folds[k] || i < bad.size();
    }
    for(std::vector<int>& c : clusters)
    {
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
    return clusters;
  }

  // Adds the faces around the vertices of `region` (true: always some on a
  // closed mesh).
  bool grow(std::vector<int>& region) const
  {
    std::vector<int> grown = region, corners;
    for(int f : region)
      for(int k = 0; k < 3; ++k)
      {
        map_.corners_around(map_.source(3 * f + k), corners);
        for(int h : corners)
          grown.push_back(Indexed_mesh::face_of(h));
      }
    std::sort(grown.begin(), grown.end());
    grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
    const bool added = grown.size() > region.size();
    region.swap(grown);
    return added;
  }

  // Whether the faces of `region` form a disk with a simple border.
  bool is_disk(const std::vector<int>& region) const
  {
    const std::unordered_set<int> in(region.begin(), region.end());
    std::unordered_set<int> vertices, border_sources;
    long long half_edges = 0;
    for(int f : region)
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        vertices.insert(map_.source(h));
        const int t = map_.twin(h);
        const bool border = t == no_index || !in.count(Indexed_mesh::face_of(t));
        half_edges += border ? 2 : 1;
        if(border && !border_sources.insert(map_.source(h)).second)
          return false;
      }
    return !border_sources.empty() && (long long)(vertices.size()) - half_edges / 2 + (long long)(region.size()) == 1;
  }

  // Adds, one ring at a time, the faces across the border of the disk
  // `region` that keep it a disk: those that share two edges with it, or
  // one edge and a third vertex outside it. Around a thin handle, growing
  // by whole rings would close the disk into an annulus; this grows along
  // the handle instead. False if no face could be added.
  bool grow_as_disk(std::vector<int>& region) const
  {
    std::unordered_set<int> in(region.begin(), region.end()), vertices;
    std::vector<int> across;
    for(int f : region)
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        vertices.insert(map_.source(h));
        const int t = map_.twin(h);
        if(t != no_index && !in.count(Indexed_mesh::face_of(t)))
          across.push_back(Indexed_mesh::face_of(t));
      }
    std::sort(across.begin(), across.end());
    across.erase(std::unique(across.begin(), across.end()), across.end());
    const std::size_t before = region.size();
    for(int f : across)
    {
      int shared = 0, opposite = no_index;
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        const int t = map_.twin(h);
        if(t != no_index && in.count(Indexed_mesh::face_of(t)))
        {
          ++shared;
          opposite = map_.source(Indexed_mesh::prev(h));
        }
      }
      if(shared == 3 || (shared == 1 && vertices.count(opposite)) || shared == 0)
        continue;
      in.insert(f);
      region.push_back(f);
      for(int h = 3 * f; h < 3 * f + 3; ++h)
        vertices.insert(map_.source(h));
    }
    std::sort(region.begin(), region.end());
    return region.size() > before;
  }

  // Adds the small components of the complement that touch `region`
  // (holes), so that the region has one border loop if it can.
  void fill_holes(std::vector<int>& region) const
  {
    const std::unordered_set<int> in(region.begin(), region.end());
    std::unordered_set<int> outside;
    const std::size_t limit = region.size() + 64;
    std::vector<int> added;
    for(int f : region)
      for(int k = 0; k < 3; ++k)
      {
        const int t = map_.twin(3 * f + k);
        if(t == no_index || in.count(Indexed_mesh::face_of(t)) || outside.count(Indexed_mesh::face_of(t)))
          continue;
        std::vector<int> component(1, Indexed_mesh::face_of(t));
        outside.insert(component.front());
        bool big = false;
        for(std::size_t head = 0; head < component.size() && !big; ++head)
          for(int j = 0; j < 3 && !big; ++j)
          {
            const int u = map_.twin(3 * component[head] + j);
            if(u == no_index || in.count(Indexed_mesh::face_of(u)) || !outside.insert(Indexed_mesh::face_of(u)).second)
              continue;
            component.push_back(Indexed_mesh::face_of(u));
            big = component.size() > limit;
          }
        if(!big)
          added.insert(added.end(), component.begin(), component.end());
      }
    region.insert(region.end(), added.begin(), added.end());
    std::sort(region.begin(), region.end());
  }

  // Adds the faces around each vertex through which the border of `region`
  // passes more than once (where two parts of the region touch at a vertex
  // only, it is not a disk); false if there is none.
  bool open_pinches(std::vector<int>& region) const
  {
    const std::unordered_set<int> in(region.begin(), region.end());
    std::unordered_map<int, int> border_out; // vertex -> border halfedges leaving it
    for(int f : region)
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        const int t = map_.twin(h);
        if(t == no_index || !in.count(Indexed_mesh::face_of(t)))
          ++border_out[map_.source(h)];
      }
    std::vector<int> added, corners;
    for(const auto& entry : border_out)
      if(entry.second > 1)
      {
        map_.corners_around(entry.first, corners);
        for(int h : corners)
          if(!in.count(Indexed_mesh::face_of(h)))
            added.push_back(Indexed_mesh::face_of(h));
      }
    if(added.empty())
      return false;
    region.insert(region.end(), added.begin(), added.end());
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    return true;
  }

  // Maps the disk `region` (grown ring by ring) again. A disk whose map has
  // a zero of higher order (two simple zeros of the form too close for the
  // disk to hold them apart) is kept as a fallback while larger disks are
  // tried, which may separate them by a chord: the conformal atlas needs
  // simple zeros. With `simple_only`, there is no fallback.
  bool repair(std::vector<int>& region, bool simple_only, std::vector<int>& windings, std::string& why)
  {
    std::vector<int> fallback;
    std::string fallback_why;
    std::vector<int> last_disk; // the last region tried that was a disk
    for(int ring = 0; ring <= 2 * max_rings && region.size() <= max_region_faces; ++ring)
    {
      // Whole rings (up to max_rings). Where a ring is not a disk, the faces
      // around the vertices where it touches itself are added; if it still
      // is not (it closed around a thin handle), the last disk grows instead
      // by the faces that keep it a disk (also after max_rings).
      std::vector<int> candidate;
      if(ring <= max_rings)
      {
        if(ring > 0)
          grow(region);
        fill_holes(region);
        candidate = region;
        for(int k = 0; k < max_pinch_rounds && !is_disk(candidate) && open_pinches(candidate); ++k)
          fill_holes(candidate);
      }
      if(ring > max_rings || !is_disk(candidate))
      {
        if(last_disk.empty() || !grow_as_disk(last_disk))
        {
          if(ring > max_rings)
            break;
        }
        else
          candidate = last_disk;
      }
      if(is_disk(candidate))
        last_disk = candidate;
      std::vector<int> found;
      if(!remap_region(candidate, found, why))
        continue;
      if(std::all_of(found.begin(), found.end(), [](int w) { return w <= 2; }))
        return commit(candidate, found, windings);
      if(fallback.empty() && !simple_only)
        fallback = candidate;
    }
    std::vector<int> found;
    if(fallback.empty() || !remap_region(fallback, found, fallback_why))
      return false;
    return commit(fallback, found, windings);
  }

  // Extracts `region` into patch_ and maps it again there; the windings of
  // its parts go to `found`.
  bool remap_region(const std::vector<int>& region, std::vector<int>& found, std::string& why)
  {
    patch_ = map_.extract(region, patch_vertices_, across_);
    label_.assign(patch_.number_of_faces(), 0);
    return develop(patch_) && remap(0, 0, found, why);
  }

  // Puts the patch mapped again by remap_region() in place of `region`.
  bool commit(const std::vector<int>& region, const std::vector<int>& found, std::vector<int>& windings)
  {
    patch_vertices_.resize(patch_.number_of_vertices(), no_index);
    across_.resize(patch_.number_of_vertices(), no_index); // new vertices are on the mesh's border if at all
    map_.replace(region, patch_, patch_vertices_, across_);
    windings.insert(windings.end(), found.begin(), found.end());
    return true;
  }

  // Translates the faces of a patch into the frame of its face 0 (false if
  // the patch is not connected).
  static bool develop(Refined_map& patch)
  {
    const std::size_t nf = patch.number_of_faces();
    std::vector<Complex> shift(nf, Complex(0., 0.));
    std::vector<char> seen(nf, 0);
    std::vector<int> queue(1, 0);
    seen[0] = 1;
    for(std::size_t head = 0; head < queue.size(); ++head)
    {
      const int f = queue[head];
      for(int h = 3 * f; h < 3 * f + 3; ++h)
      {
        const int t = patch.twin(h);
        if(t == no_index || seen[std::size_t(Indexed_mesh::face_of(t))])
          continue;
        const int g = Indexed_mesh::face_of(t);
        seen[std::size_t(g)] = 1;
        shift[std::size_t(g)] = shift[std::size_t(f)] - patch.transition(h);
        queue.push_back(g);
      }
    }
    if(queue.size() != nf)
      return false;
    for(std::size_t h = 0; h < 3 * nf; ++h)
      patch.uv(int(h)) += shift[h / 3];
    return true;
  }

  bool in_disk(int f, int label) const { return label_[std::size_t(f)] == label; }

  // Whether halfedge h of a face of the disk is on the disk's border.
  bool on_border(int h, int label) const
  {
    const int t = patch_.twin(h);
    return t == no_index || !in_disk(Indexed_mesh::face_of(t), label);
  }

  // The border loop of the faces labelled `label`, and its images; false
  // unless they form a disk with a simple border.
  bool find_loop(Disk& disk) const
  {
    std::unordered_map<int, int> out; // vertex -> border halfedge leaving it
    std::unordered_set<int> vertices;
    long long faces = 0, half_edges = 0;
    int first = no_index;
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
    {
      if(!in_disk(int(f), disk.label))
        continue;
      ++faces;
      for(int h = int(3 * f); h < int(3 * f + 3); ++h)
      {
        vertices.insert(patch_.source(h));
        half_edges += on_border(h, disk.label) ? 2 : 1;
        if(!on_border(h, disk.label))
          continue;
        if(!out.emplace(patch_.source(h), h).second)
          return false; // the border passes twice through a vertex
        if(first == no_index)
          first = h;
      }
    }
    if(first == no_index || (long long)(vertices.size()) - half_edges / 2 + faces != 1)
      return false;
    disk.loop.clear();
    disk.polygon.clear();
    disk.on_mesh_border.clear();
    int h = first;
    do
    {
      disk.loop.push_back(patch_.source(h));
      disk.polygon.push_back(patch_.uv(h));
      const std::size_t v = std::size_t(patch_.source(h));
      disk.on_mesh_border.push_back(patch_.twin(h) == no_index && (v >= across_.size() || across_[v] == no_index));
      const auto next = out.find(patch_.target(h));
      h = next == out.end() ? no_index : next->second;
    } while(h != no_index && h != first && disk.loop.size() <= out.size());
    return h == first && disk.loop.size() == out.size();
  }

  // Maps the disk of faces labelled `label` again, keeping its border's
  // images; on success appends the winding of each part to `windings`.
  // `parent_border` is the border length of the disk this one was cut from
  // by a chord: a disk without a kernel is cut along a chord with a kernel
  // on one side only if it is smaller than its parent, since such cuts need
  // not shrink the side without one, and a chain of them that does not
  // shrink costs a search over all chords at every level for nothing
  // (seconds on a disk of 80 border vertices, helmet.off of CGAL's data).
  bool remap(int label, int depth, std::vector<int>& windings, std::string& why,
             std::size_t parent_border = std::numeric_limits<std::size_t>::max())
  {
    Disk disk;
    disk.label = label;
    if(!find_loop(disk))
    {
      why = "the faces around the fold do not form a disk";
      return false;
    }
    if(std::any_of(disk.on_mesh_border.begin(), disk.on_mesh_border.end(), [](char b) { return b != 0; }))
      return half_fan(disk, windings, why);
    Complex z;
    std::size_t i = 0, j = 0;
    if(kernel_point(disk.polygon, z, nullptr))
    {
      // Two zeros or more inside: as simple zeros on two sides of a chord if possible.
      if(winding_around(disk.polygon, z) > 2 && depth < max_chord_depth && choose_chord(disk, depth, true, false, i, j))
        return split_along_chord(disk, depth, i, j, windings, why);
      return fan(disk, z, windings, why);
    }
    if(depth < max_chord_depth && choose_chord(disk, depth, false, disk.polygon.size() < parent_border, i, j))
      return split_along_chord(disk, depth, i, j, windings, why);
    why = "no point, nor any two points on either side of a chord, see the border of the disk counterclockwise";
    return false;
  }

  // The fan construction described at the top of this file.
  bool fan(const Disk& disk, Complex z, std::vector<int>& windings, std::string& why)
  {
    const std::vector<Complex>& polygon = disk.polygon;
    const std::size_t n = polygon.size();
    std::vector<double> theta(n);
    double total = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      theta[i] = std::arg((polygon[(i + 1) % n] - z) / (polygon[i] - z));
      total += theta[i];
    }
    const int winding = int(std::lround(total / (2. * 3.14159265358979323846)));
    if(winding < 1)
    {
      why = "the border does not wind around its kernel";
      return false;
    }
    std::vector<Complex> circle(n);
    double alpha = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      circle[i] = std::polar(1., alpha);
      alpha += theta[i] / double(winding);
    }
    std::vector<Complex> position;
    if(!embed(disk, circle, position))
    {
      why = "the Tutte embedding folds in round-off";
      return false;
    }
    const int centre = insert_origin(disk.label, position);
    if(centre == no_index)
    {
      why = "0 is not inside the embedding";
      return false;
    }
    std::unordered_map<int, int> loop_index;
    std::vector<std::pair<int, int> > rays;
    for(std::size_t i = 0; i < n; ++i)
    {
      loop_index.emplace(disk.loop[i], int(i));
      rays.emplace_back(centre, disk.loop[i]);
    }
    std::vector<int> segment_of;
    if(!cut_rays(disk, position, rays, segment_of, why))
      return false;
    // The image of every vertex of the disk, then of every corner.
    std::unordered_map<int, Complex> image;
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
      for(int h = int(3 * f); h < int(3 * f + 3) && in_disk(int(f), disk.label); ++h)
      {
        const int v = patch_.source(h);
        if(image.count(v))
          continue;
        const Complex x = position[std::size_t(v)];
        const auto on_loop = loop_index.find(v);
        if(v == centre)
          image[v] = z;
        else if(on_loop != loop_index.end())
          image[v] = polygon[std::size_t(on_loop->second)];
        else if(segment_of[std::size_t(v)] != no_index)
        {
          const std::size_t i = std::size_t(segment_of[std::size_t(v)]);
          image[v] = z + (std::real(x * std::conj(circle[i])) / std::norm(circle[i])) * (polygon[i] - z);
        }
        else
        {
          const std::size_t i = sector_of(circle, x);
          const Complex a = circle[i], b = circle[(i + 1) % n];
          const double det = cross2(a, b);
          image[v] = z + (cross2(x, b) / det) * (polygon[i] - z) + (cross2(a, x) / det) * (polygon[(i + 1) % n] - z);
        }
      }
    if(!set_disk_images(disk, image, why))
      return false;
    windings.push_back(winding);
    return true;
  }

  // Cuts the disk of `position` along the segments `rays` from the branch
  // point (cut_segments()); false, saying why, if that fails or folds it.
  bool cut_rays(const Disk& disk, std::vector<Complex>& position, const std::vector<std::pair<int, int> >& rays,
                std::vector<int>& segment_of, std::string& why)
  {
    if(!cut_segments(disk, position, rays, segment_of))
    {
      why = "the segments from the branch point cannot be cut in round-off";
      return false;
    }
    if(!all_positive(disk.label, position))
    {
      why = "the segments fold the embedding in round-off";
      return false;
    }
    return true;
  }

  // Gives each corner of the disk the image of its vertex; false, saying
  // why, if a new triangle is not positive.
  bool set_disk_images(const Disk& disk, const std::unordered_map<int, Complex>& image, std::string& why)
  {
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
    {
      if(!in_disk(int(f), disk.label))
        continue;
      for(int h = int(3 * f); h < int(3 * f + 3); ++h)
        patch_.uv(h) = image.at(patch_.source(h));
      if(!patch_.is_positive(int(f)))
      {
        why = "a new triangle is flat in round-off";
        return false;
      }
    }
    return true;
  }

  // A disk that meets the border of the mesh, along one chain of border
  // edges from c0 to ck, mapped again keeping that border horizontal: the
  // rest of its border (the arc from ck to c0) keeps its images, the branch
  // point goes on the border at z, on the line of the border's image, seen
  // counterclockwise from every edge of the arc; the disk is embedded in
  // the upper half of the unit disk (the arc on the half circle, the chain
  // on the diameter by length, with 0 at its middle), and each sector over
  // an arc edge is mapped affinely onto the triangle of z and that edge, so
  // the chain maps to the segments from z to the images of c0 and ck (a
  // boundary zero when both lie on the same side of z).
  bool half_fan(const Disk& disk, std::vector<int>& windings, std::string& why)
  {
    const std::size_t n = disk.loop.size();
    // The chain: loop edges s, s + 1, ..., e - 1 (cyclically) on the mesh border.
    std::size_t s = 0;
    while(s < n && !(disk.on_mesh_border[s] && !disk.on_mesh_border[(s + n - 1) % n]))
      ++s;
    if(s == n)
    {
      why = "the whole border of the disk is the mesh's";
      return false;
    }
    std::size_t e = s;
    while(disk.on_mesh_border[e % n])
      ++e;
    e %= n;
    for(std::size_t i = e; i != s; i = (i + 1) % n)
      if(disk.on_mesh_border[i])
      {
        why = "the fold meets the border of the mesh in several places";
        return false;
      }
    // The arc: loop vertices e, e + 1, ..., s (from ck to c0).
    std::vector<int> arc;
    std::vector<Complex> image;
    for(std::size_t i = e; ; i = (i + 1) % n)
    {
      arc.push_back(disk.loop[i]);
      image.push_back(disk.polygon[i]);
      if(i == s)
        break;
    }
    const double y0 = image.front().imag(), scale = std::abs(image.back() - image.front()) + std::abs(image[1] - image[0]);
    if(!(std::abs(image.back().imag() - y0) <= 1e-9 * scale) || arc.size() < 3)
    {
      why = "the border of the mesh does not map to a horizontal line";
      return false;
    }
    // z = (x, y0) left of every arc edge: an interval of x.
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i + 1 < arc.size(); ++i)
    {
      const Complex p = image[i], d = image[i + 1] - p;
      // cross(d, z - p) = d.x (y0 - p.y) - d.y (x - p.x) > 0
      const double c = d.real() * (y0 - p.imag());
      if(d.imag() > 0.)
        hi = std::min(hi, p.real() + c / d.imag());
      else if(d.imag() < 0.)
        lo = std::max(lo, p.real() + c / d.imag());
      else if(!(c > 0.))
        lo = hi = 0.;
    }
    if(!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    {
      why = "no point of the border's line sees the rest of the disk's border counterclockwise";
      return false;
    }
    const Complex z(0.5 * (lo + hi), y0);
    for(std::size_t i = 0; i + 1 < arc.size(); ++i)
      if(orientation_sign(image[i], image[i + 1], z) <= 0)
      {
        why = "no point of the border's line sees the rest of the disk's border counterclockwise";
        return false;
      }
    const double pi = 3.14159265358979323846;
    std::vector<double> theta(arc.size() - 1);
    double total = 0.;
    for(std::size_t i = 0; i + 1 < arc.size(); ++i)
      total += theta[i] = std::arg((image[i + 1] - z) / (image[i] - z));
    const int half_turns = int(std::lround(total / pi));
    if(half_turns < 1)
    {
      why = "the border does not turn around the branch point";
      return false;
    }
    // The half disk: the arc on the half circle, the chain on the diameter.
    std::vector<Complex> circle(n);
    std::vector<Complex> half_circle(arc.size());
    double alpha = 0.;
    for(std::size_t i = 0; i < arc.size(); ++i)
    {
      half_circle[i] = i + 1 == arc.size() ? Complex(-1., 0.) : std::polar(1., alpha);
      if(i + 1 < arc.size())
        alpha += theta[i] / double(half_turns);
    }
    // Edges joining two chain vertices inside the disk would lie on the
    // diameter: split them first (their new vertices are inside).
    std::unordered_set<int> on_chain;
    for(std::size_t i = s; ; i = (i + 1) % n)
    {
      on_chain.insert(disk.loop[i]);
      if(i == e)
        break;
    }
    for(bool split = true; split;)
    {
      split = false;
      for(std::size_t f = 0; f < patch_.number_of_faces() && !split; ++f)
        for(int h = int(3 * f); h < int(3 * f + 3) && in_disk(int(f), disk.label) && !split; ++h)
          if(patch_.twin(h) != no_index && in_disk(Indexed_mesh::face_of(patch_.twin(h)), disk.label) &&
             on_chain.count(patch_.source(h)) && on_chain.count(patch_.target(h)))
          {
            split_edge(h, 0.5);
            split = true;
          }
    }
    std::vector<double> along(1, 0.); // chain length from c0
    for(std::size_t i = s; i != e; i = (i + 1) % n)
    {
      const std::array<double, 3> d = difference(patch_.point(disk.loop[(i + 1) % n]), patch_.point(disk.loop[i]));
      along.push_back(along.back() + std::sqrt(dot(d, d)));
    }
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t from_e = (i + n - e) % n, from_s = (i + n - s) % n;
      if(from_e < arc.size())
        circle[i] = half_circle[from_e];
      else
        circle[i] = Complex(-1. + 2. * along[from_s] / along.back(), 0.);
    }
    std::vector<Complex> position;
    if(!embed(disk, circle, position))
    {
      why = "the Tutte embedding folds in round-off";
      return false;
    }
    // The branch point: 0, on a chain vertex or edge.
    int centre = no_index;
    for(std::size_t i = s; i != e && centre == no_index; i = (i + 1) % n)
    {
      const int a = disk.loop[i], b = disk.loop[(i + 1) % n];
      const double xa = position[std::size_t(a)].real(), xb = position[std::size_t(b)].real();
      if(xa == 0.)
        centre = a;
      else if(xa < 0. && xb > 0.)
      {
        std::vector<int> corners;
        patch_.corners_around(a, corners);
        for(int h : corners)
          if(patch_.target(h) == b && patch_.twin(h) == no_index && centre == no_index)
          {
            centre = split_edge(h, -xa / (xb - xa));
            position.push_back(Complex(0., 0.));
          }
      }
    }
    if(centre == no_index)
    {
      why = "the middle of the border chain is not found";
      return false;
    }
    std::unordered_map<int, int> arc_index;
    std::unordered_set<int> chain;
    for(std::size_t i = s; i != e; i = (i + 1) % n)
      chain.insert(disk.loop[i]);
    chain.insert(centre);
    std::vector<std::pair<int, int> > rays;
    for(std::size_t i = 0; i < arc.size(); ++i)
    {
      arc_index.emplace(arc[i], int(i));
      if(i > 0 && i + 1 < arc.size())
        rays.emplace_back(centre, arc[i]);
    }
    std::vector<int> segment_of;
    if(!cut_rays(disk, position, rays, segment_of, why))
      return false;
    std::unordered_map<int, Complex> mapped;
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
      for(int h = int(3 * f); h < int(3 * f + 3) && in_disk(int(f), disk.label); ++h)
      {
        const int v = patch_.source(h);
        if(mapped.count(v))
          continue;
        const Complex x = position[std::size_t(v)];
        const auto on_arc = arc_index.find(v);
        if(v == centre)
          mapped[v] = z;
        else if(on_arc != arc_index.end())
          mapped[v] = image[std::size_t(on_arc->second)];
        else if(segment_of[std::size_t(v)] != no_index)
        {
          // Ray k goes to arc vertex k + 1.
          const std::size_t i = std::size_t(segment_of[std::size_t(v)]) + 1;
          mapped[v] = z + (std::real(x * std::conj(half_circle[i])) / std::norm(half_circle[i])) * (image[i] - z);
        }
        else if(chain.count(v))
          mapped[v] = z + std::abs(x.real()) * ((x.real() > 0. ? image.front() : image.back()) - z);
        else
        {
          std::size_t i = 0;
          while(i + 2 < arc.size() && !(orientation_sign(Complex(0., 0.), half_circle[i + 1], x) < 0))
            ++i;
          const Complex a = half_circle[i], b = half_circle[i + 1];
          const double det = cross2(a, b);
          mapped[v] = z + (cross2(x, b) / det) * (image[i] - z) + (cross2(a, x) / det) * (image[i + 1] - z);
        }
      }
    if(!set_disk_images(disk, mapped, why))
      return false;
    windings.push_back(half_turns);
    return true;
  }

  // Cuts the disk along a straight chord of its embedding between two
  // border vertices whose two sides both have a kernel, maps the chord onto
  // the segment between the two images, and maps each side with fan().
  // The chord (i, j) of the disk's border whose worse side has the largest
  // kernel, relative to the side's size; failing that (with
  // `one_sided`, and unless `simple_zeros`), the one whose better side has.
  // With `simple_zeros`, both sides must turn at most twice around their
  // kernels (so that two zeros in a disk stay two simple zeros). False if
  // there is none.
  bool choose_chord(const Disk& disk, int depth, bool simple_zeros, bool one_sided, std::size_t& best_i,
                    std::size_t& best_j) const
  {
    const std::vector<Complex>& polygon = disk.polygon;
    const std::size_t n = polygon.size();
    std::size_t one_i = n, one_j = n;
    best_i = best_j = n;
    double best = 0., best_one = 0.;
    // A side's kernel is that of the border edges it has, clipped by the
    // chord: the first, going on from one chord to the next, costs one clip
    // per chord instead of one per edge of the side.
    const std::vector<Complex> box = bounding_square(polygon);
    std::vector<Complex> side, chain, kernel, scratch;
    std::vector<double> quality_after(n, 0.); // of side 1, polygon[j..i], for each j
    for(std::size_t i = 0; i < n; ++i)
    {
      // Side 1 of (i, j) from j = n - 1 (or n - 2 for i = 0) down: the edges j -> ... -> i.
      chain = box;
      std::fill(quality_after.begin(), quality_after.end(), 0.);
      for(std::size_t k = (i + n - 1) % n; k != i + 1 && k != (i + 1) % n && chain.size() >= 3; k = (k + n - 1) % n)
      {
        clip(chain, polygon[k], polygon[(k + 1) % n], scratch);
        const std::size_t j = k;
        if(j < i + 2 || (i == 0 && j + 1 == n))
          continue;
        kernel = chain;
        clip(kernel, polygon[i], polygon[j], scratch);
        quality_after[j] = side_quality(polygon, j, i, kernel, simple_zeros, side);
      }
      // Side 0 from j = i + 2 up: the edges i -> ... -> j.
      chain = box;
      clip(chain, polygon[i], polygon[(i + 1) % n], scratch);
      for(std::size_t j = i + 2; j < n && (i > 0 || j + 1 < n); ++j)
      {
        clip(chain, polygon[j - 1], polygon[j], scratch);
        std::array<double, 2> quality{{0., quality_after[j]}};
        if(chain.size() >= 3)
        {
          kernel = chain;
          clip(kernel, polygon[j], polygon[i], scratch);
          quality[0] = side_quality(polygon, i, j, kernel, simple_zeros, side);
        }
        const double worse = std::min(quality[0], quality[1]), better = std::max(quality[0], quality[1]);
        if(worse > best)
        {
          best = worse;
          best_i = i;
          best_j = j;
        }
        if(better > best_one)
        {
          best_one = better;
          one_i = i;
          one_j = j;
        }
      }
    }
    if(best_i == n && one_sided && !simple_zeros && depth + 1 < max_chord_depth)
    {
      best_i = one_i;
      best_j = one_j;
    }
    return best_i != n;
  }

  // The quality of the side polygon[from], polygon[from + 1], ...,
  // polygon[to] of a chord, given its kernel: the kernel's area over the
  // side's perimeter squared, 0 where it has no kernel_point() (or, with
  // `simple_zeros`, turns more than twice around it).
  static double side_quality(const std::vector<Complex>& polygon, std::size_t from, std::size_t to,
                             const std::vector<Complex>& kernel, bool simple_zeros, std::vector<Complex>& side)
  {
    side.clear();
    for(std::size_t k = from;; k = (k + 1) % polygon.size())
    {
      side.push_back(polygon[k]);
      if(k == to)
        break;
    }
    double area = 0.;
    Complex z;
    if(!point_in_kernel(side, kernel, z, &area) || (simple_zeros && winding_around(side, z) > 2))
      return 0.;
    return area / perimeter_squared(side);
  }

  static int winding_around(const std::vector<Complex>& polygon, Complex z)
  {
    double total = 0.;
    for(std::size_t i = 0; i < polygon.size(); ++i)
      total += std::arg((polygon[(i + 1) % polygon.size()] - z) / (polygon[i] - z));
    return int(std::lround(total / (2. * 3.14159265358979323846)));
  }

  // Cuts the disk along the chord (best_i, best_j) of choose_chord(),
  // maps the chord onto the segment between the two images, and maps each
  // side again.
  bool split_along_chord(const Disk& disk, int depth, std::size_t best_i, std::size_t best_j,
                         std::vector<int>& windings, std::string& why)
  {
    const std::vector<Complex>& polygon = disk.polygon;
    const std::size_t n = polygon.size();
    // Any convex embedding: border vertices on the unit circle by length.
    std::vector<double> length(n);
    double total = 0.;
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::array<double, 3> d = difference(patch_.point(disk.loop[(k + 1) % n]), patch_.point(disk.loop[k]));
      length[k] = std::sqrt(dot(d, d));
      total += length[k];
    }
    std::vector<Complex> circle(n);
    double alpha = 0.;
    for(std::size_t k = 0; k < n; ++k)
    {
      circle[k] = std::polar(1., alpha);
      alpha += 2. * 3.14159265358979323846 * length[k] / total;
    }
    std::vector<Complex> position;
    if(!embed(disk, circle, position))
    {
      why = "the Tutte embedding folds in round-off";
      return false;
    }
    const int from = disk.loop[best_i], to = disk.loop[best_j];
    std::vector<int> segment_of;
    if(!cut_segments(disk, position, {{from, to}}, segment_of))
    {
      why = "a chord cannot be cut in round-off";
      return false;
    }
    // Images of the chord's vertices, by their place along it.
    const Complex a = position[std::size_t(from)], b = position[std::size_t(to)];
    const Complex pa = polygon[best_i], pb = polygon[best_j];
    const int other = int(label_.size()) + 1; // a label no face has
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
    {
      if(!in_disk(int(f), disk.label))
        continue;
      for(int h = int(3 * f); h < int(3 * f + 3); ++h)
      {
        const int v = patch_.source(h);
        if(v != from && v != to && std::size_t(v) < segment_of.size() && segment_of[std::size_t(v)] == 0)
          patch_.uv(h) = pa + (std::real((position[std::size_t(v)] - a) * std::conj(b - a)) / std::norm(b - a)) * (pb - pa);
      }
      // The side of i..j (left of the chord from j to i) keeps the label.
      const Complex centroid = (position[std::size_t(patch_.source(int(3 * f)))] +
                                position[std::size_t(patch_.source(int(3 * f + 1)))] +
                                position[std::size_t(patch_.source(int(3 * f + 2)))]) / 3.;
      if(orientation_sign(a, b, centroid) > 0)
        label_[f] = other;
    }
    return remap(disk.label, depth + 1, windings, why, n) && remap(other, depth + 1, windings, why, n);
  }

  static double perimeter_squared(const std::vector<Complex>& polygon)
  {
    double p = 0.;
    for(std::size_t k = 0; k < polygon.size(); ++k)
      p += std::abs(polygon[(k + 1) % polygon.size()] - polygon[k]);
    return p * p;
  }

  // A point strictly left of every edge of the closed polygon (the centroid
  // of the polygon's kernel), checked with exact predicates; `area`, if
  // given, receives the kernel's area.
  static bool kernel_point(const std::vector<Complex>& polygon, Complex& z, double* area)
  {
    std::vector<Complex> kernel = bounding_square(polygon), scratch;
    for(std::size_t i = 0; i < polygon.size() && kernel.size() >= 3; ++i)
      clip(kernel, polygon[i], polygon[(i + 1) % polygon.size()], scratch);
    return point_in_kernel(polygon, kernel, z, area);
  }

  // A square around the polygon, padded by its size: what its kernel is
  // clipped from.
  static std::vector<Complex> bounding_square(const std::vector<Complex>& polygon)
  {
    double x0 = polygon[0].real(), x1 = x0, y0 = polygon[0].imag(), y1 = y0;
    for(const Complex& p : polygon)
    {
      x0 = std::min(x0, p.real()); x1 = std::max(x1, p.real());
      y0 = std::min(y0, p.imag()); y1 = std::max(y1, p.imag());
    }
    const double pad = (x1 - x0) + (y1 - y0);
    return {{x0 - pad, y0 - pad}, {x1 + pad, y0 - pad}, {x1 + pad, y1 + pad}, {x0 - pad, y1 + pad}};
  }

  // Clips the convex polygon `kernel` to the left of the line a -> b (in
  // doubles); `scratch` is working space, kept by the caller so that a loop
  // of clips allocates nothing once the two vectors are large enough.
  static void clip(std::vector<Complex>& kernel, Complex a, Complex b, std::vector<Complex>& scratch)
  {
    if(kernel.size() < 3)
      return;
    clip_to_left(kernel, a, b - a, scratch);
    kernel.swap(scratch);
  }

  // The centroid z of `kernel`, the polygon's kernel as clipped in doubles,
  // when it has an area and z sees every edge of the polygon
  // counterclockwise (exact predicates), with the kernel's area.
  static bool point_in_kernel(const std::vector<Complex>& polygon, const std::vector<Complex>& kernel, Complex& z,
                              double* area)
  {
    if(kernel.size() < 3)
      return false;
    double doubled_area = 0.;
    Complex centroid(0., 0.);
    for(std::size_t k = 1; k + 1 < kernel.size(); ++k)
    {
      const Complex p = kernel[k] - kernel[0], q = kernel[k + 1] - kernel[0];
      const double a = cross2(p, q);
      doubled_area += a;
      centroid += a * (p + q) / 3.;
    }
    if(!(doubled_area > 0.))
      return false;
    z = kernel[0] + centroid / doubled_area;
    const std::size_t n = polygon.size();
    for(std::size_t i = 0; i < n; ++i)
      if(orientation_sign(polygon[i], polygon[(i + 1) % n], z) <= 0)
        return false;
    if(area)
      *area = 0.5 * doubled_area;
    return true;
  }

  // Tutte embedding of the disk with mean value weights (Floater 2003) from
  // the surface's geometry: the loop's vertices at `circle`, each interior
  // vertex the weighted mean of its neighbours (a sparse LU: the weights
  // are not symmetric, and a disk grown around many folds has thousands of
  // vertices, where a dense solve took most of the repair). False unless
  // every face comes out positive.
  bool embed(const Disk& disk, const std::vector<Complex>& circle, std::vector<Complex>& position) const
  {
    const std::size_t nv = patch_.number_of_vertices();
    position.assign(nv, Complex(0., 0.));
    std::vector<int> row(nv, no_index);
    for(std::size_t i = 0; i < disk.loop.size(); ++i)
      row[std::size_t(disk.loop[i])] = -2 - int(i);
    int n = 0;
    std::vector<int> interior;
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
      for(int h = int(3 * f); h < int(3 * f + 3) && in_disk(int(f), disk.label); ++h)
        if(row[std::size_t(patch_.source(h))] == no_index)
        {
          row[std::size_t(patch_.source(h))] = n++;
          interior.push_back(patch_.source(h));
        }
    for(std::size_t i = 0; i < disk.loop.size(); ++i)
      position[std::size_t(disk.loop[i])] = circle[i];
    if(n > 0)
    {
      std::vector<Eigen::Triplet<double> > entries;
      Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 2);
      for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
        for(int h = int(3 * f); h < int(3 * f + 3) && in_disk(int(f), disk.label); ++h)
        {
          const int i = patch_.source(h), j = patch_.target(h), l = patch_.source(Indexed_mesh::prev(h));
          const int r = row[std::size_t(i)];
          if(r < 0)
            continue;
          const std::array<double, 3> pi = patch_.point(i);
          const std::array<double, 3> a = difference(patch_.point(j), pi), c = difference(patch_.point(l), pi);
          const double la = std::sqrt(dot(a, a)), lc = std::sqrt(dot(c, c));
          const std::array<double, 3> x = cross(a, c);
          const double half_tangent = std::sqrt(dot(x, x)) / (la * lc + dot(a, c)); // tan(angle / 2)
          if(!std::isfinite(half_tangent) || !(la > 0.) || !(lc > 0.))
            return false;
          for(const auto& [other, l_other] : {std::make_pair(j, la), std::make_pair(l, lc)})
          {
            const double w = half_tangent / l_other;
            entries.emplace_back(r, r, w);
            const int s = row[std::size_t(other)];
            if(s >= 0)
              entries.emplace_back(r, s, -w);
            else
            {
              b(r, 0) += w * circle[std::size_t(-2 - s)].real();
              b(r, 1) += w * circle[std::size_t(-2 - s)].imag();
            }
          }
        }
      Eigen::SparseMatrix<double> A(n, n);
      A.setFromTriplets(entries.begin(), entries.end()); // duplicates are summed
      Eigen::SparseLU<Eigen::SparseMatrix<double> > lu;
      lu.analyzePattern(A);
      lu.factorize(A); // info() is set by factorize() only
      if(lu.info() != Eigen::Success)
        return false;
      const Eigen::MatrixXd x = lu.solve(b);
      for(int k = 0; k < n; ++k)
      {
        if(!std::isfinite(x(k, 0)) || !std::isfinite(x(k, 1)))
          return false;
        position[std::size_t(interior[std::size_t(k)])] = Complex(x(k, 0), x(k, 1));
      }
    }
    return all_positive(disk.label, position);
  }

  bool all_positive(int label, const std::vector<Complex>& position) const
  {
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
      if(in_disk(int(f), label) &&
         orientation_sign(position[std::size_t(patch_.source(int(3 * f)))], position[std::size_t(patch_.source(int(3 * f + 1)))],
                          position[std::size_t(patch_.source(int(3 * f + 2)))]) <= 0)
        return false;
    return true;
  }

  // Splits keep the labels: the new faces are in the disk of the face split.
  int split_edge(int h, double s)
  {
    const int t = patch_.twin(h);
    const int a = label_[std::size_t(Indexed_mesh::face_of(h))];
    const int b = t == no_index ? a : label_[std::size_t(Indexed_mesh::face_of(t))];
    const int v = patch_.split_edge(h, s);
    label_.push_back(a);
    if(t != no_index)
      label_.push_back(b);
    return v;
  }

  int split_face(int f, const std::array<double, 3>& w)
  {
    const int v = patch_.split_face(f, w);
    label_.resize(patch_.number_of_faces(), label_[std::size_t(f)]);
    return v;
  }

  // Makes the point 0 of the embedding a vertex (splitting the face or the
  // edge it lies in) and returns it.
  int insert_origin(int label, std::vector<Complex>& position)
  {
    constexpr double near_edge = 1e-9; // distance to an edge over its length, below which the origin is on it
    const Complex origin(0., 0.);
    for(std::size_t f = 0; f < patch_.number_of_faces(); ++f)
    {
      if(!in_disk(int(f), label))
        continue;
      std::array<int, 3> s;
      std::array<Complex, 3> p;
      for(int k = 0; k < 3; ++k)
        p[std::size_t(k)] = position[std::size_t(patch_.source(int(3 * f) + k))];
      for(int k = 0; k < 3; ++k)
        s[std::size_t(k)] = orientation_sign(p[std::size_t(k)], p[std::size_t((k + 1) % 3)], origin);
      if(s[0] < 0 || s[1] < 0 || s[2] < 0)
        continue;
      // Strictly inside, but nearer one edge than round-off tells apart (a
      // mirror-symmetric disk puts the origin on its mirror's edge, up to the
      // last digits): on that edge. Splitting the face would make a sliver
      // whose segments, cut near the origin, give flat images.
      int near = -1, nears = 0;
      for(int k = 0; k < 3; ++k)
      {
        const Complex a = p[std::size_t(k)], b = p[std::size_t((k + 1) % 3)];
        if(std::abs(cross2(b - a, origin - a)) < near_edge * std::norm(b - a))
        {
          near = k;
          ++nears;
        }
      }
      if(nears == 1 && s[0] + s[1] + s[2] == 3)
        s[std::size_t(near)] = 0;
      const int zeros = int(s[0] == 0) + int(s[1] == 0) + int(s[2] == 0);
      if(zeros >= 2)
      {
        for(int k = 0; k < 3; ++k)
          if(p[std::size_t(k)] == origin)
            return patch_.source(int(3 * f) + k);
        return no_index;
      }
      if(zeros == 1)
      {
        const int k = s[0] == 0 ? 0 : s[1] == 0 ? 1 : 2;
        const Complex a = p[std::size_t(k)], b = p[std::size_t((k + 1) % 3)];
        const int v = split_edge(int(3 * f) + k, std::real((origin - a) * std::conj(b - a)) / std::norm(b - a));
        position.push_back(origin);
        return v;
      }
      const double total = cross2(p[1] - p[0], p[2] - p[0]);
      const int v = split_face(int(f), {{cross2(p[1] - origin, p[2] - origin) / total,
                                         cross2(p[2] - origin, p[0] - origin) / total,
                                         cross2(p[0] - origin, p[1] - origin) / total}});
      position.push_back(origin);
      return v;
    }
    return no_index;
  }

  // Cuts the disk along straight segments of the embedding, each from a
  // vertex to a vertex (two segments meet at most at an end), so that each
  // becomes a path of edges: every segment is walked over the faces,
  // noting where it crosses edges, then every face crossed is cut into the
  // convex pieces between its chords, each triangulated from one corner
  // (no three corners of a piece are collinear). Every new face lies in a
  // face of the disk. Where a segment passes within a twentieth of an edge
  // of an inside vertex that can move onto it without turning a face over,
  // that vertex is moved instead, so that no sliver is made. `segment_of`
  // receives the segment of each vertex on one (but their ends).
  bool cut_segments(const Disk& disk, std::vector<Complex>& position, const std::vector<std::pair<int, int> >& segments,
                    std::vector<int>& segment_of)
  {
    segment_of.assign(patch_.number_of_vertices(), no_index);
    std::unordered_set<int> fixed(disk.loop.begin(), disk.loop.end()); // vertices that may not move
    for(const auto& sg : segments)
      fixed.insert(sg.first);
    Segment_cutter cutter(patch_);
    for(std::size_t k = 0; k < segments.size(); ++k)
      if(!walk(disk, position, segments[k].first, segments[k].second, int(k), fixed, cutter, segment_of))
        return false;
    // Positions of the crossings from their edges' final ends.
    position.resize(patch_.number_of_vertices());
    cutter.for_each_crossing([&](int x, int u, int v, double s) {
      position[std::size_t(x)] = (1. - s) * position[std::size_t(u)] + s * position[std::size_t(v)];
    });
    const std::size_t faces = patch_.number_of_faces();
    if(!cutter.cut([&](int h) { return position[std::size_t(patch_.source(h))]; }))
      return false;
    label_.resize(patch_.number_of_faces(), disk.label);
    (void)faces;
    segment_of.resize(patch_.number_of_vertices(), no_index);
    return true;
  }

  // Walks segment `k` from vertex a to vertex b; see cut_segments().
  bool walk(const Disk& disk, std::vector<Complex>& position, int a, int b, int k, std::unordered_set<int>& fixed,
            Segment_cutter& cutter, std::vector<int>& segment_of)
  {
    const Complex pa = position[std::size_t(a)], pb = position[std::size_t(b)], d = pb - pa;
    auto side = [&](int v) { return orientation_sign(pa, pb, position[std::size_t(v)]); };
    auto ahead = [&](int from, int v) {
      return std::real((position[std::size_t(v)] - position[std::size_t(from)]) * std::conj(d)) > 0.;
    };
    auto mark = [&](int v) {
      segment_of.resize(std::max(segment_of.size(), std::size_t(v) + 1), no_index);
      if(v != a && v != b)
        segment_of[std::size_t(v)] = k;
      fixed.insert(v);
    };
    std::vector<int> corners;
    int u = a;
    for(std::size_t guard = 0; guard < 4 * patch_.number_of_faces() + 8; ++guard)
    {
      if(u == b)
        return true;
      // The face around u that the segment enters, and the edge it leaves by
      // (from the vertex on its right to the vertex on its left).
      patch_.corners_around(u, corners);
      int exit = no_index, next_vertex = no_index;
      for(int h : corners)
      {
        if(!in_disk(Indexed_mesh::face_of(h), disk.label))
          continue;
        const int x = patch_.target(h), y = patch_.source(Indexed_mesh::prev(h));
        if(side(x) == 0 && ahead(u, x))
        {
          next_vertex = x; // along an edge
          break;
        }
        if(side(x) < 0 && side(y) > 0)
        {
          exit = Indexed_mesh::next(h);
          break;
        }
      }
      if(next_vertex != no_index)
      {
        mark(next_vertex);
        u = next_vertex;
        continue;
      }
      if(exit == no_index)
        return false;
      int entry = u; // the point where the segment entered the current face,
      std::pair<int, int> entry_edge(no_index, no_index); // and the ends of its edge if not a vertex
      for(;;)
      {
        const int f = Indexed_mesh::face_of(exit);
        const int p = patch_.source(exit), q = patch_.target(exit); // p right, q left
        const double sp = cross2(d, position[std::size_t(p)] - pa), sq = cross2(d, position[std::size_t(q)] - pa);
        const double s = sp / (sp - sq);
        int through = no_index;
        const double sliver = 0.05;
        auto movable = [&](int v) { return !fixed.count(v) && v != entry_edge.first && v != entry_edge.second; };
        if(s < sliver && movable(p) && move_onto_line(position, p, pa, pb, disk.label))
          through = p;
        else if(1. - s < sliver && movable(q) && move_onto_line(position, q, pa, pb, disk.label))
          through = q;
        if(through != no_index)
        {
          if(entry_edge.first != no_index) // else entry and `through` are joined by an edge of f
            cutter.chord(f, entry, through);
          mark(through);
          u = through;
          break;
        }
        const int x = cutter.crossing(exit, s);
        mark(x);
        cutter.chord(f, entry, x);
        // Into the face across, entering at x.
        const int t = patch_.twin(exit);
        if(t == no_index || !in_disk(Indexed_mesh::face_of(t), disk.label))
          return false;
        entry = x;
        entry_edge = std::make_pair(p, q);
        const int w = patch_.source(Indexed_mesh::prev(t));
        const int ow = side(w);
        if(ow == 0)
        {
          cutter.chord(Indexed_mesh::face_of(t), entry, w);
          mark(w);
          u = w;
          break;
        }
        exit = ow > 0 ? Indexed_mesh::next(t) : Indexed_mesh::prev(t);
      }
    }
    return false;
  }

  // Moves vertex v onto the line through `start` and `end`, if every face
  // around it (all in the disk) stays positive.
  bool move_onto_line(std::vector<Complex>& position, int v, Complex start, Complex end, int label) const
  {
    const Complex d = end - start;
    std::vector<int> corners;
    patch_.corners_around(v, corners);
    for(int h : corners)
      if(!in_disk(Indexed_mesh::face_of(h), label))
        return false;
    const Complex old = position[std::size_t(v)];
    position[std::size_t(v)] = start + (std::real((old - start) * std::conj(d)) / std::norm(d)) * d;
    for(int h : corners)
      if(orientation_sign(position[std::size_t(v)], position[std::size_t(patch_.target(h))],
                          position[std::size_t(patch_.source(Indexed_mesh::prev(h)))]) <= 0)
      {
        position[std::size_t(v)] = old;
        return false;
      }
    return true;
  }

  // The sector (0, c_i, c_i+1) holding point x (x off the segments).
  static std::size_t sector_of(const std::vector<Complex>& circle, Complex x)
  {
    const std::size_t n = circle.size();
    for(std::size_t i = 0; i < n; ++i)
      if(orientation_sign(Complex(0., 0.), circle[i], x) >= 0 &&
         orientation_sign(Complex(0., 0.), circle[(i + 1) % n], x) < 0)
        return i;
    return 0;
  }

  Refined_map& map_;
  const std::vector<int>* input_face_; // per face of the map's mesh, where it is a refinement of the input
  Refined_map patch_;            // the disk being mapped again
  std::vector<int> patch_vertices_; // per patch vertex: the vertex of the map (extract())
  std::vector<int> across_;      // per patch vertex on its border: the map's halfedge across
  std::vector<int> label_;       // per patch face: the disk it belongs to
};

CGAL_GCP_INLINE_FUNCTION
Fold_repair_result repair_folds(Refined_map& map, const std::vector<int>* input_face)
{
  return Fold_repair(map, input_face).run();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_IMPL_H
