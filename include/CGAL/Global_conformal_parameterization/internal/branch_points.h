// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H

#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <string>
#include <vector>

// Zeros of a holomorphic form as branch points of its map.
//
// A map that is linear on triangles can branch only at vertices. Near a
// simple zero the map of a form behaves like z -> z^2, which turns the
// neighbourhood twice around the zero's image; where the zero falls inside a
// face (or on an edge) the linear map cannot, and it folds: that face, and
// sometimes a few around it, are mapped with reversed orientation. Here each
// fold is cut out with a disk of faces R around it and R is mapped again,
// with the zero as a new vertex, so that every triangle is positive:
// - the image of the border of R (kept: the map outside R does not change)
//   is a closed polygon P; a point z from which every edge of P is seen
//   counterclockwise (the kernel of P, an intersection of half-planes) is
//   the image of the branch point, and P then winds w times around z
//   (w = 2 at a simple zero, 1 where the fold holds no zero);
// - R is mapped one-to-one onto a convex polygon C (its border vertices on
//   the unit circle at angles that advance by 1/w of the angle under which z
//   sees each edge of P): a Tutte embedding with mean value weights of the
//   surface's geometry, one-to-one by Floater's theorem;
// - the point 0 of C is the zero; R is split there, and along the segments
//   from 0 to every border vertex of C (edges and faces split where the
//   segments cross them, so every new triangle lies inside one input face);
// - each sector (0, c_i, c_i+1) of C is mapped affinely onto the triangle
//   (z, P_i, P_i+1): positive triangles onto positive triangles, so every
//   new triangle is positive, and the sectors' images wind w times around z.
// The kernel may be empty when R is too small: R then grows by a ring of
// faces and the construction is tried again.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

struct Fold_repair_result
{
  std::size_t folded_faces = 0;    // non-positive faces of the input map
  std::size_t regions = 0;         // disks mapped again
  std::vector<int> region_windings; // w of each region
  std::string failure;             // empty on success
};

class Fold_repair
{
public:
  static constexpr int max_rings = 6;
  static constexpr std::size_t max_region_faces = 4000;

  explicit Fold_repair(Refined_map& map) : map_(map) {}

  Fold_repair_result run()
  {
    Fold_repair_result result;
    std::vector<std::vector<int> > clusters = folded_clusters(result.folded_faces);
    for(std::vector<int>& region : clusters)
    {
      int winding = 0;
      std::string why;
      if(!repair(region, winding, why))
      {
        const Face_point at{map_.parent(region.front()), {{1. / 3, 1. / 3, 1. / 3}}};
        result.failure = "the map folds near input face " + std::to_string(at.face) + " and no disk of up to " +
                         std::to_string(max_rings) + " rings around it can be mapped again without a fold (" +
                         why + ")";
        return result;
      }
      ++result.regions;
      result.region_windings.push_back(winding);
    }
    return result;
  }

private:
  // The faces that are not positive, grouped: two share a group when their
  // closed stars (the faces around their vertices) overlap. Returns the
  // union of the closed stars of each group, faces sorted.
  std::vector<std::vector<int> > folded_clusters(std::size_t& folded)
  {
    const std::size_t nf = map_.number_of_faces();
    std::vector<int> bad;
    for(std::size_t f = 0; f < nf; ++f)
      if(!map_.is_positive(int(f)))
        bad.push_back(int(f));
    folded = bad.size();
    std::vector<std::vector<int> > stars;
    std::vector<int> corners;
    for(int f : bad)
    {
      std::vector<int> star;
      for(int k = 0; k < 3; ++k)
      {
        map_.corners_around(map_.source(3 * f + k), corners);
        for(int h : corners)
          star.push_back(Indexed_mesh::face_of(h));
      }
      std::sort(star.begin(), star.end());
      star.erase(std::unique(star.begin(), star.end()), star.end());
      stars.push_back(star);
    }
    // Union-find over the stars, through the faces they hold.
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
      std::vector<int>& c = clusters[std::size_t(cluster_of[std::size_t(root)])];
      c.insert(c.end(), stars[i].begin(), stars[i].end());
    }
    for(std::vector<int>& c : clusters)
    {
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
    return clusters;
  }

  // Adds the faces around the vertices of `region`.
  void grow(std::vector<int>& region) const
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
    region.swap(grown);
  }

  // Adds the faces of the small components of the complement that touch
  // `region` (holes), so that the region has one border loop if it can.
  void fill_holes(std::vector<int>& region) const
  {
    std::vector<char> in(map_.number_of_faces(), 0);
    for(int f : region)
      in[std::size_t(f)] = 1;
    std::vector<char> outside(map_.number_of_faces(), 0);
    const std::size_t limit = 4 * region.size() + 64;
    std::vector<int> added;
    for(int f : region)
      for(int k = 0; k < 3; ++k)
      {
        const int t = map_.twin(3 * f + k);
        if(t == no_index)
          continue;
        const int start = Indexed_mesh::face_of(t);
        if(in[std::size_t(start)] || outside[std::size_t(start)])
          continue;
        // Breadth first over faces outside the region, up to `limit`.
        std::vector<int> component(1, start);
        outside[std::size_t(start)] = 1;
        bool big = false;
        for(std::size_t head = 0; head < component.size() && !big; ++head)
          for(int j = 0; j < 3 && !big; ++j)
          {
            const int u = map_.twin(3 * component[head] + j);
            if(u == no_index)
              continue;
            const int g = Indexed_mesh::face_of(u);
            if(in[std::size_t(g)] || outside[std::size_t(g)])
              continue;
            outside[std::size_t(g)] = 1;
            component.push_back(g);
            big = component.size() > limit;
          }
        if(!big)
          added.insert(added.end(), component.begin(), component.end());
      }
    region.insert(region.end(), added.begin(), added.end());
    std::sort(region.begin(), region.end());
  }

  bool repair(std::vector<int>& region, int& winding, std::string& why)
  {
    for(int ring = 0; ring <= max_rings && region.size() <= max_region_faces; ++ring)
    {
      if(ring > 0)
        grow(region);
      fill_holes(region);
      if(remap(region, winding, why))
        return true;
      if(getenv("GCP_DEBUG")) std::cerr << "ring " << ring << ": " << why << "\n";
    }
    return false;
  }

  // One attempt on a disk R = `region`.
  bool remap(const std::vector<int>& region, int& winding, std::string& why)
  {
    std::vector<int> vertices, across;
    Refined_map patch = map_.extract(region, vertices, across);
    const std::size_t nv = vertices.size();
    // Develop R into the frame of its first face.
    if(!develop(patch))
    {
      why = "not a disk";
      return false;
    }
    // Its border loop, counterclockwise around R.
    std::vector<int> loop;
    if(!border_loop(patch, nv, loop))
    {
      why = "not a disk (" + std::to_string(region.size()) + " faces)";
      return false;
    }
    for(int h : loop)
      if(across[std::size_t(patch.source(h))] == no_index)
      {
        why = "the fold touches the border of the mesh";
        return false;
      }
    // (Vertices, not halfedges: the splits below renumber halfedges.)
    const std::size_t n = loop.size();
    std::vector<Complex> polygon(n);
    std::vector<int> loop_vertex(n);
    for(std::size_t i = 0; i < n; ++i)
    {
      polygon[i] = patch.uv(loop[i]);
      loop_vertex[i] = patch.source(loop[i]);
    }
    Complex z;
    if(getenv("GCP_DEBUG")) { double turn=0; Complex mean(0,0); double len=0, minlen=1e300;
      for(std::size_t i=0;i<n;++i){ Complex a=polygon[(i+1)%n]-polygon[i], b=polygon[(i+2)%n]-polygon[(i+1)%n]; turn+=std::arg(b/a); mean+=polygon[i]/double(n); len+=std::abs(a); minlen=std::min(minlen,std::abs(a));}
      double wind=0; for(std::size_t i=0;i<n;++i) wind+=std::arg((polygon[(i+1)%n]-mean)/(polygon[i]-mean));
      std::cerr<<"P: n "<<n<<" turning "<<turn/(2*M_PI)<<" winding about mean "<<wind/(2*M_PI)<<" perimeter "<<len<<" min edge "<<minlen<<"\n";
      if(getenv("GCP_DUMP")) for(auto&p:polygon) std::cerr<<p.real()<<" "<<p.imag()<<"\n"; }
    if(!kernel_point(polygon, z))
    {
      why = "no point sees the border of the disk counterclockwise";
      return false;
    }
    // Angles under which z sees the edges, and the winding number.
    std::vector<double> theta(n);
    double total = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      theta[i] = std::arg((polygon[(i + 1) % n] - z) / (polygon[i] - z));
      total += theta[i];
    }
    const double two_pi = 2. * 3.14159265358979323846;
    winding = int(std::lround(total / two_pi));
    if(winding < 1)
    {
      why = "the border does not wind around its kernel";
      return false;
    }
    // Border vertices on the unit circle.
    std::vector<Complex> position(nv, Complex(0., 0.));
    std::vector<int> loop_index(nv, no_index);
    std::vector<Complex> circle(n);
    double alpha = 0.;
    for(std::size_t i = 0; i < n; ++i)
    {
      circle[i] = std::polar(1., alpha);
      alpha += theta[i] / double(winding);
      const int v = loop_vertex[i];
      position[std::size_t(v)] = circle[i];
      loop_index[std::size_t(v)] = int(i);
    }
    if(!tutte_embedding(patch, loop_index, position) || !all_positive(patch, position))
    {
      why = "the Tutte embedding folds in round-off";
      return false;
    }
    // The branch point at 0, then the segments from it to every border vertex.
    const int centre = insert_origin(patch, position);
    if(centre == no_index)
    {
      why = "0 is not inside the embedding";
      return false;
    }
    loop_index.resize(patch.number_of_vertices(), no_index);
    std::vector<int> ray_of(patch.number_of_vertices(), no_index);
    for(std::size_t i = 0; i < n; ++i)
      if(!cut_ray(patch, position, ray_of, loop_index, centre, loop_vertex[i], int(i)))
      {
        why = "a segment from the branch point does not reach the border";
        return false;
      }
    loop_index.resize(patch.number_of_vertices(), no_index);
    ray_of.resize(patch.number_of_vertices(), no_index);
    if(!all_positive(patch, position))
    {
      if(getenv("GCP_DEBUG")) std::cerr << "C not positive after rays\n";
      why = "the segments fold the embedding";
      return false;
    }
    // The image of every vertex, then of every corner.
    std::vector<Complex> image(patch.number_of_vertices());
    for(std::size_t v = 0; v < image.size(); ++v)
    {
      const Complex x = position[v];
      if(int(v) == centre)
        image[v] = z;
      else if(loop_index[v] != no_index)
        image[v] = polygon[std::size_t(loop_index[v])];
      else if(ray_of[v] != no_index)
      {
        const Complex c = circle[std::size_t(ray_of[v])];
        const double t = std::real(x * std::conj(c)) / std::norm(c);
        image[v] = z + t * (polygon[std::size_t(ray_of[v])] - z);
      }
      else
      {
        const std::size_t i = sector_of(circle, x);
        const Complex a = circle[i], b = circle[(i + 1) % n];
        const double det = cross2(a, b);
        const double l1 = cross2(x, b) / det, l2 = cross2(a, x) / det;
        image[v] = z + l1 * (polygon[i] - z) + l2 * (polygon[(i + 1) % n] - z);
      }
    }
    for(std::size_t h = 0; h < 3 * patch.number_of_faces(); ++h)
      patch.uv(int(h)) = image[std::size_t(patch.source(int(h)))];
    for(std::size_t f = 0; f < patch.number_of_faces(); ++f)
      if(!patch.is_positive(int(f)))
      {
        if(getenv("GCP_DEBUG")) { std::cerr << "flat face " << f << " w " << winding << ":"; for(int k=0;k<3;++k){ int v=patch.source(int(3*f)+k); std::cerr << " [v" << v << " C" << position[std::size_t(v)] << " ray " << ray_of[std::size_t(v)] << " loop " << loop_index[std::size_t(v)] << " uv " << image[std::size_t(v)] << "]";} std::cerr << " centre " << centre << "\n"; }
        why = "a new triangle is flat in round-off";
        return false;
      }
    vertices.resize(patch.number_of_vertices(), no_index);
    map_.replace(region, patch, vertices, across);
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

  // The border halfedges of a disk patch in order (each starting where the
  // last ended); false unless the patch is a disk with a simple border.
  static bool border_loop(const Refined_map& patch, std::size_t nv, std::vector<int>& loop)
  {
    std::vector<int> out(nv, no_index);
    std::size_t count = 0;
    long long edges2 = 0;
    for(std::size_t h = 0; h < 3 * patch.number_of_faces(); ++h)
    {
      if(patch.twin(int(h)) != no_index)
      {
        ++edges2;
        continue;
      }
      edges2 += 2;
      int& o = out[std::size_t(patch.source(int(h)))];
      if(o != no_index)
      { if(getenv("GCP_DEBUG")) std::cerr << "pinched at " << patch.source(int(h)) << "\n";
        return false; } // the border passes twice through a vertex
      o = int(h);
      ++count;
    }
    if(count < 3)
      return false;
    loop.clear();
    int h = 0;
    while(patch.twin(h) != no_index)
      ++h;
    const int start = h;
    do
    {
      loop.push_back(h);
      h = out[std::size_t(patch.target(h))];
    } while(h != no_index && h != start && loop.size() <= count);
    const long long euler = (long long)(nv) - edges2 / 2 + (long long)(patch.number_of_faces());
    if(getenv("GCP_DEBUG")) std::cerr << "border loop: count " << count << " loop " << loop.size() << " euler " << euler << " closed " << (h == start) << "\n";
    return h == start && loop.size() == count && euler == 1;
  }

  // A point strictly left of every edge of the closed polygon (the centroid
  // of the polygon's kernel), checked with exact predicates.
  static bool kernel_point(const std::vector<Complex>& polygon, Complex& z)
  {
    double x0 = polygon[0].real(), x1 = x0, y0 = polygon[0].imag(), y1 = y0;
    for(const Complex& p : polygon)
    {
      x0 = std::min(x0, p.real()); x1 = std::max(x1, p.real());
      y0 = std::min(y0, p.imag()); y1 = std::max(y1, p.imag());
    }
    const double pad = (x1 - x0) + (y1 - y0);
    std::vector<Complex> kernel{{x0 - pad, y0 - pad}, {x1 + pad, y0 - pad}, {x1 + pad, y1 + pad}, {x0 - pad, y1 + pad}};
    const std::size_t n = polygon.size();
    for(std::size_t i = 0; i < n && !kernel.empty(); ++i)
    {
      const Complex a = polygon[i], d = polygon[(i + 1) % n] - a;
      std::vector<Complex> clipped;
      for(std::size_t k = 0; k < kernel.size(); ++k)
      {
        const Complex p = kernel[k], q = kernel[(k + 1) % kernel.size()];
        const double sp = cross2(d, p - a), sq = cross2(d, q - a);
        if(sp >= 0.)
          clipped.push_back(p);
        if((sp >= 0.) != (sq >= 0.))
          clipped.push_back(p + (sp / (sp - sq)) * (q - p));
      }
      kernel.swap(clipped);
    }
    if(kernel.size() < 3)
      return false;
    double area = 0.;
    Complex centroid(0., 0.);
    for(std::size_t k = 0; k < kernel.size(); ++k)
    {
      const Complex p = kernel[k] - kernel[0], q = kernel[(k + 1) % kernel.size()] - kernel[0];
      const double a = cross2(p, q);
      area += a;
      centroid += a * (p + q) / 3.;
    }
    if(!(area > 0.))
      return false;
    z = kernel[0] + centroid / area;
    for(std::size_t i = 0; i < n; ++i)
      if(orientation_sign(polygon[i], polygon[(i + 1) % n], z) <= 0)
        return false;
    return true;
  }

  // Mean value coordinates (Floater 2003) of the interior vertices, from the
  // surface's geometry; border vertices keep `position`. Solves the dense
  // system of the interior vertices (a few per fold).
  static bool tutte_embedding(const Refined_map& patch, const std::vector<int>& loop_index,
                              std::vector<Complex>& position)
  {
    const std::size_t nv = patch.number_of_vertices();
    std::vector<int> row(nv, no_index);
    int n = 0;
    for(std::size_t v = 0; v < nv; ++v)
      if(loop_index[v] == no_index)
        row[v] = n++;
    if(n == 0)
      return true;
    std::vector<std::array<double, 3> > point(nv);
    for(std::size_t v = 0; v < nv; ++v)
      point[v] = patch.point(int(v));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(n, 1);
    for(std::size_t f = 0; f < patch.number_of_faces(); ++f)
      for(int k = 0; k < 3; ++k)
      {
        const int h = int(3 * f) + k;
        const int i = patch.source(h), j = patch.target(h), l = patch.source(Indexed_mesh::prev(h));
        if(row[std::size_t(i)] == no_index)
          continue;
        const std::array<double, 3> a = difference(point[std::size_t(j)], point[std::size_t(i)]);
        const std::array<double, 3> c = difference(point[std::size_t(l)], point[std::size_t(i)]);
        const double la = std::sqrt(dot(a, a)), lc = std::sqrt(dot(c, c));
        const std::array<double, 3> x = cross(a, c);
        const double half_tangent = std::sqrt(dot(x, x)) / (la * lc + dot(a, c)); // tan(angle / 2)
        if(!std::isfinite(half_tangent) || !(la > 0.) || !(lc > 0.))
          return false;
        for(const auto& [other, length] : {std::make_pair(j, la), std::make_pair(l, lc)})
        {
          const double w = half_tangent / length;
          A(row[std::size_t(i)], row[std::size_t(i)]) += w;
          if(row[std::size_t(other)] != no_index)
            A(row[std::size_t(i)], row[std::size_t(other)]) -= w;
          else
            b(row[std::size_t(i)], 0) += w * position[std::size_t(other)];
        }
      }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const Eigen::MatrixXd re = lu.solve(Eigen::MatrixXd(b.real())), im = lu.solve(Eigen::MatrixXd(b.imag()));
    for(std::size_t v = 0; v < nv; ++v)
      if(row[v] != no_index)
      {
        position[v] = Complex(re(row[v], 0), im(row[v], 0));
        if(!std::isfinite(position[v].real()) || !std::isfinite(position[v].imag()))
          return false;
      }
    return true;
  }

  static bool all_positive(const Refined_map& patch, const std::vector<Complex>& position)
  {
    for(std::size_t f = 0; f < patch.number_of_faces(); ++f)
      if(orientation_sign(position[std::size_t(patch.source(int(3 * f)))], position[std::size_t(patch.source(int(3 * f + 1)))],
                          position[std::size_t(patch.source(int(3 * f + 2)))]) <= 0)
        return false;
    return true;
  }

  // Makes the point 0 of the embedding a vertex (splitting the face or the
  // edge it lies in) and returns it.
  static int insert_origin(Refined_map& patch, std::vector<Complex>& position)
  {
    const Complex origin(0., 0.);
    for(std::size_t f = 0; f < patch.number_of_faces(); ++f)
    {
      std::array<int, 3> s;
      std::array<Complex, 3> p;
      for(int k = 0; k < 3; ++k)
        p[std::size_t(k)] = position[std::size_t(patch.source(int(3 * f) + k))];
      for(int k = 0; k < 3; ++k)
        s[std::size_t(k)] = orientation_sign(p[std::size_t(k)], p[std::size_t((k + 1) % 3)], origin);
      if(s[0] < 0 || s[1] < 0 || s[2] < 0)
        continue;
      const int zeros = int(s[0] == 0) + int(s[1] == 0) + int(s[2] == 0);
      if(zeros >= 2)
      {
        for(int k = 0; k < 3; ++k)
          if(p[std::size_t(k)] == origin)
            return patch.source(int(3 * f) + k);
        return no_index;
      }
      if(zeros == 1)
      {
        const int k = s[0] == 0 ? 0 : s[1] == 0 ? 1 : 2;
        const Complex a = p[std::size_t(k)], b = p[std::size_t((k + 1) % 3)];
        const double t = std::real((origin - a) * std::conj(b - a)) / std::norm(b - a);
        const int v = patch.split_edge(int(3 * f) + k, t);
        position.push_back(origin);
        return v;
      }
      const double total = cross2(p[1] - p[0], p[2] - p[0]);
      const std::array<double, 3> w{{cross2(p[1] - origin, p[2] - origin) / total,
                                     cross2(p[2] - origin, p[0] - origin) / total,
                                     cross2(p[0] - origin, p[1] - origin) / total}};
      const int v = patch.split_face(int(f), w);
      position.push_back(origin);
      return v;
    }
    return no_index;
  }

  // Walks the segment from `from` (at 0) to border vertex `to`, splitting
  // the edges it crosses, so that it becomes a path of edges; marks its
  // vertices with `ray`. Where the segment passes within a twentieth of an
  // edge of an interior vertex that can move onto it without turning a
  // face over, that vertex is moved instead, so that no sliver is made.
  static bool cut_ray(Refined_map& patch, std::vector<Complex>& position, std::vector<int>& ray_of,
                      const std::vector<int>& loop_index, int from, int to, int ray)
  {
    const Complex origin(0., 0.), d = position[std::size_t(to)];
    std::vector<int> corners;
    int u = from;
    for(std::size_t guard = 0; guard < 4 * patch.number_of_faces() + 8; ++guard)
    {
      if(u == to)
        return true;
      patch.corners_around(u, corners);
      const Complex pu = position[std::size_t(u)];
      int next_vertex = no_index;
      for(int h : corners)
      {
        const int x = patch.target(h), y = patch.source(Indexed_mesh::prev(h));
        const Complex px = position[std::size_t(x)], py = position[std::size_t(y)];
        const int ox = orientation_sign(origin, d, px), oy = orientation_sign(origin, d, py);
        if(ox == 0 && std::real((px - pu) * std::conj(d)) > 0.)
        {
          next_vertex = x;
          break;
        }
        if(!(ox < 0 && oy > 0))
          continue;
        // The segment crosses edge x -> y (halfedge next(h)), if beyond u.
        const double sx = cross2(d, px), sy = cross2(d, py);
        const double s = sx / (sx - sy);
        const Complex q = px + s * (py - px);
        if(!(std::real((q - pu) * std::conj(d)) > 0.))
          continue;
        const double sliver = 0.05;
        for(const auto& [w, fraction] : {std::make_pair(x, s), std::make_pair(y, 1. - s)})
          if(fraction < sliver && (std::size_t(w) >= loop_index.size() || loop_index[std::size_t(w)] == no_index) &&
             ray_of[std::size_t(w)] == no_index &&
             w != from && move_onto_line(patch, position, w, d, [&](int a) {
               return a == from || a == to || ray_of[std::size_t(a)] == ray;
             }))
          {
            next_vertex = w;
            break;
          }
        if(next_vertex == no_index)
        {
          next_vertex = patch.split_edge(Indexed_mesh::next(h), s);
          position.push_back(q);
        }
        break;
      }
      if(getenv("GCP_DEBUG")) { for(std::size_t hh=0;hh<3*patch.number_of_faces();++hh){ int t=patch.twin(int(hh)); if(patch.source(int(hh))==patch.target(int(hh))) std::cerr<<"degenerate face "<<hh/3<<"\n"; if(t!=no_index&&(patch.twin(t)!=int(hh)||patch.source(t)!=patch.target(int(hh)))) std::cerr<<"bad twin "<<hh<<"\n";} }
      if(next_vertex == no_index)
      {
        if(getenv("GCP_DEBUG")) { std::cerr << "ray stuck at " << u << " pos " << pu << " target " << d << " corners";
          for(int h : corners) std::cerr << " [" << position[std::size_t(patch.target(h))] << " " << orientation_sign(origin,d,position[std::size_t(patch.target(h))]) << "]";
          std::cerr << "\n"; }
        return false;
      }
      u = next_vertex;
      ray_of.resize(patch.number_of_vertices(), no_index);
      if(getenv("GCP_DEBUG") && u != to && ray_of[std::size_t(u)] != no_index) std::cerr << "vertex " << u << " on rays " << ray_of[std::size_t(u)] << " and " << ray << "\n";
      if(u != to)
        ray_of[std::size_t(u)] = ray;
    }
    return false;
  }

  // Moves interior vertex v onto the line through 0 of direction d, if every
  // face around it stays positive and none would have three corners on the
  // segment (`on_segment`: the vertices already on it).
  template <class On_segment>
  static bool move_onto_line(const Refined_map& patch, std::vector<Complex>& position, int v, Complex d,
                             On_segment on_segment)
  {
    std::vector<int> corners;
    patch.corners_around(v, corners);
    for(int h : corners)
      if(on_segment(patch.target(h)) && on_segment(patch.source(Indexed_mesh::prev(h))))
        return false;
    const Complex old = position[std::size_t(v)];
    position[std::size_t(v)] = (std::real(old * std::conj(d)) / std::norm(d)) * d;
    for(int h : corners)
      if(orientation_sign(position[std::size_t(v)], position[std::size_t(patch.target(h))],
                          position[std::size_t(patch.source(Indexed_mesh::prev(h)))]) <= 0)
      {
        position[std::size_t(v)] = old;
        return false;
      }
    return true;
  }

  // The sector (0, c_i, c_i+1) holding point x strictly (x off the rays).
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
};

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H
