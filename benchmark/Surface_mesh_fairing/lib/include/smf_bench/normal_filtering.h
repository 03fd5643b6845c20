// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two feature-preserving peers, each at its authors' defaults: the face
// normals are filtered, and the vertices fitted to the filtered normals.
//  - Bilateral normal filtering (Zheng, Fu, Au, Tai, IEEE TVCG 2011), local
//    scheme, their Eq. (5):
//      n_i <- normalise( sum_{j in N(i)} A_j W_c(|c_i - c_j|) W_s(|n_i - n_j|) n_j ),
//    N(i) the faces sharing a vertex with face i (i excluded), W(x) =
//    exp(-x^2 / (2 sigma^2)), sigma_c = d (below), sigma_s = 0.35: 20 normal
//    iterations on the noisy mesh (A, c and d stay), then 10 vertex iterations.
//  - Guided normal filtering (Zhang, Deng, Zhang, Bouaziz, Liu, Pacific
//    Graphics 2015), local scheme: the joint bilateral filter, their Eq. (3),
//      n_i <- normalise( sum_{j in N(i)} A_j K_s(|c_i - c_j|) K_r(|g_i - g_j|) n_j ),
//    N(i) the faces reached from i through shared vertices whose centroids lie
//    within 2 d of c_i on the noisy mesh (i included), sigma_s = d, sigma_r =
//    0.35. Each of its 20 iterations takes n, A, c and d from the current
//    points, filters once and moves the vertices 10 times (their program does
//    so; the paper leaves the interleaving open). The guidance g_i (Sec. 4.1):
//    each face j has a patch P_j, j and the faces sharing a vertex with it;
//    among the patches that hold i (j = i or j sharing a vertex with i), the
//    one of smallest consistency H(P) = D(P) R(P) gives g_i, its area-weighted
//    mean normal. D(P) is the largest |n_k - n_l| over pairs of faces of P;
//    R(P) = max phi(e) / (eps + sum phi(e)) over the edges e inside P (both
//    faces in P), phi(e) = |n_k - n_l| of its two faces, eps = 1e-9.
// d is the mean distance between the centroids of edge-adjacent faces. The
// vertex update of both (Sun, Rosin, Martin, Langbein 2007; Zheng's Eq. (9)),
// repeated with the centroids of the current points:
//   x_v += 1/|F_v| sum_{f in F_v} n_f (n_f . (c_f - x_v)).
// Border vertices stay, as with every peer of smf_bench/peers.h (the CAD
// meshes are closed). Everything runs over flat arrays built once, in time
// linear in the faces (the neighbourhoods are bounded by the radius).
#ifndef SMF_BENCH_NORMAL_FILTERING_H
#define SMF_BENCH_NORMAL_FILTERING_H

#include <smf_bench/metrics.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace smf_bench {
namespace normal_filtering {

typedef std::uint32_t Index;
constexpr Index none = Index(-1);

/// A compressed list of lists: the items of list i are items[begin[i] .. begin[i + 1]).
struct Lists
{
  std::vector<Index> begin, items;
  std::size_t size(Index i) const { return begin[i + 1] - begin[i]; }
  const Index* first(Index i) const { return items.data() + begin[i]; }
  const Index* last(Index i) const { return items.data() + begin[i + 1]; }
};

/// The connectivity the filters read, built once: triangles, the faces of
/// each vertex, the faces sharing a vertex with each face (itself excluded,
/// ascending), the face across each edge of each face.
struct Connectivity
{
  std::vector<std::array<Index, 3> > tri;
  std::vector<std::array<Index, 3> > across;  // across[f][k]: the face across edge (tri[f][k], tri[f][k+1])
  Lists vertex_faces, face_ring;
  std::vector<char> border;

  explicit Connectivity(const Mesh& m)
  {
    if(m.has_garbage()) throw std::invalid_argument("normal filtering: the mesh has removed elements");
    const std::size_t nv = num_vertices(m), nf = num_faces(m);
    tri.resize(nf);
    across.resize(nf);
    border.assign(nv, 0);
    for(Face f : faces(m))
    {
      auto h = halfedge(f, m);
      for(int k = 0; k < 3; ++k, h = next(h, m))
      {
        tri[f][k] = Index(source(h, m));
        const Face g = face(opposite(h, m), m);
        across[f][k] = g == Mesh::null_face() ? none : Index(g);
      }
    }
    for(Vertex v : vertices(m)) border[v] = bool(CGAL::is_border(v, m));
    vertex_faces.begin.assign(nv + 1, 0);
    for(const auto& t : tri)
      for(Index v : t) ++vertex_faces.begin[v + 1];
    for(std::size_t v = 0; v < nv; ++v) vertex_faces.begin[v + 1] += vertex_faces.begin[v];
    vertex_faces.items.resize(3 * nf);
    std::vector<Index> fill(vertex_faces.begin.begin(), vertex_faces.begin.end() - 1);
    for(Index f = 0; f < nf; ++f)
      for(Index v : tri[f]) vertex_faces.items[fill[v]++] = f;
    face_ring.begin.assign(1, 0);
    std::vector<Index> ring;
    for(Index f = 0; f < nf; ++f)
    {
      ring.clear();
      for(Index v : tri[f]) ring.insert(ring.end(), vertex_faces.first(v), vertex_faces.last(v));
      std::sort(ring.begin(), ring.end());
      ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      for(Index g : ring)
        if(g != f) face_ring.items.push_back(g);
      face_ring.begin.push_back(Index(face_ring.items.size()));
    }
  }

  std::size_t number_of_faces() const { return tri.size(); }
  std::size_t number_of_vertices() const { return border.size(); }
};

inline std::vector<Point> points_of(const Mesh& m)
{
  std::vector<Point> x(num_vertices(m));
  for(Vertex v : vertices(m)) x[v] = m.point(v);
  return x;
}

/// Unit normals, areas and centroids of the faces at the points `x`.
struct Face_geometry
{
  std::vector<Vector> n;
  std::vector<double> A;
  std::vector<Point> c;

  Face_geometry(const Connectivity& mc, const std::vector<Point>& x)
    : n(mc.number_of_faces()), A(mc.number_of_faces()), c(mc.number_of_faces())
  {
    for(std::size_t f = 0; f < mc.number_of_faces(); ++f)
    {
      const Point &a = x[mc.tri[f][0]], &b = x[mc.tri[f][1]], &p = x[mc.tri[f][2]];
      const Vector N = CGAL::cross_product(b - a, p - a);
      const double l = std::sqrt(N.squared_length());
      A[f] = 0.5 * l;
      n[f] = l > 0. ? N / l : Vector(0, 0, 0);
      c[f] = CGAL::centroid(a, b, p);
    }
  }
};

/// d: the mean distance between the centroids of edge-adjacent faces.
inline double mean_centroid_distance(const Connectivity& mc, const Face_geometry& G)
{
  double s = 0.;
  std::size_t k = 0;
  for(std::size_t f = 0; f < mc.number_of_faces(); ++f)
    for(Index g : mc.across[f])
      if(g != none && g > f) s += std::sqrt(CGAL::squared_distance(G.c[f], G.c[g])), ++k;
  return k ? s / double(k) : 0.;
}

/// 1 / (2 sigma^2): the product of two Gaussian weights is exp(-(x^2 c + y^2 r)), one exp.
inline double inverse_variance(double sigma) { return 1. / (2. * sigma * sigma); }

/// The faces reached from each face through shared vertices whose centroids
/// lie within `radius` of its own, itself first (a search that only goes on
/// from faces inside the radius).
inline Lists radius_neighbourhoods(const Connectivity& mc, const std::vector<Point>& c, double radius)
{
  Lists N;
  N.begin.assign(1, 0);
  std::vector<Index> stamp(mc.number_of_faces(), none);
  const double r2 = radius * radius;
  for(Index f = 0; f < mc.number_of_faces(); ++f)
  {
    const std::size_t start = N.items.size();
    N.items.push_back(f);
    stamp[f] = f;
    for(std::size_t q = start; q < N.items.size(); ++q)
      for(const Index* g = mc.face_ring.first(N.items[q]); g != mc.face_ring.last(N.items[q]); ++g)
        if(stamp[*g] != f)
        {
          stamp[*g] = f;
          if(CGAL::squared_distance(c[f], c[*g]) <= r2) N.items.push_back(*g);
        }
    N.begin.push_back(Index(N.items.size()));
  }
  return N;
}

/// One bilateral iteration (Zheng et al., Eq. 5) of the normals `n`.
inline std::vector<Vector> bilateral_iteration(const Connectivity& mc, const Face_geometry& G, const std::vector<Vector>& n,
                                               double sigma_c, double sigma_s)
{
  std::vector<Vector> out(n.size());
  const double c = inverse_variance(sigma_c), r = inverse_variance(sigma_s);
  for(Index f = 0; f < n.size(); ++f)
  {
    Vector s(0, 0, 0);
    for(const Index* g = mc.face_ring.first(f); g != mc.face_ring.last(f); ++g)
      s = s + G.A[*g] * std::exp(-CGAL::squared_distance(G.c[f], G.c[*g]) * c - (n[f] - n[*g]).squared_length() * r) * n[*g];
    out[f] = s.squared_length() > 0. ? unit(s) : n[f];
  }
  return out;
}

/// The consistency H(P) = D(P) R(P) of the patch `patch` of the normals `n`
/// (`stamp[k] == id` marks its faces) and its area-weighted mean normal.
inline std::pair<double, Vector> consistency(const Connectivity& mc, const Face_geometry& G, const std::vector<Vector>& n,
                                             const std::vector<Index>& patch, const std::vector<Index>& stamp, Index id)
{
  double D = 0., phi_max = 0., phi_sum = 0.;
  Vector s(0, 0, 0);
  for(std::size_t a = 0; a < patch.size(); ++a)
  {
    const Index k = patch[a];
    s = s + G.A[k] * n[k];
    for(std::size_t b = a + 1; b < patch.size(); ++b) D = std::max(D, (n[k] - n[patch[b]]).squared_length());
    for(Index l : mc.across[k])
      if(l != none && l > k && stamp[l] == id)
      {
        const double phi = std::sqrt((n[k] - n[l]).squared_length());
        phi_max = std::max(phi_max, phi), phi_sum += phi;
      }
  }
  return {std::sqrt(D) * phi_max / (1e-9 + phi_sum), s.squared_length() > 0. ? unit(s) : n[patch.front()]};
}

/// The guidance normals of guided filtering (Sec. 4.1) from the normals `n`.
inline std::vector<Vector> guidance(const Connectivity& mc, const Face_geometry& G, const std::vector<Vector>& n)
{
  const std::size_t nf = n.size();
  std::vector<std::pair<double, Vector> > H(nf);
  std::vector<Index> stamp(nf, none), patch;
  for(Index j = 0; j < nf; ++j)
  {
    patch.assign(1, j);
    patch.insert(patch.end(), mc.face_ring.first(j), mc.face_ring.last(j));
    for(Index k : patch) stamp[k] = j;
    H[j] = consistency(mc, G, n, patch, stamp, j);
  }
  std::vector<Vector> g(nf);
  for(Index i = 0; i < nf; ++i)
  {
    Index best = i;
    for(const Index* j = mc.face_ring.first(i); j != mc.face_ring.last(i); ++j)
      if(H[*j].first < H[best].first) best = *j;
    g[i] = H[best].second;
  }
  return g;
}

/// One joint bilateral iteration (Zhang et al., Eq. 3) of the normals `n` over the neighbourhoods `N`.
inline std::vector<Vector> guided_iteration(const Lists& N, const Face_geometry& G, const std::vector<Vector>& n,
                                            const std::vector<Vector>& g, double sigma_s, double sigma_r)
{
  std::vector<Vector> out(n.size());
  const double c = inverse_variance(sigma_s), r = inverse_variance(sigma_r);
  for(Index f = 0; f < n.size(); ++f)
  {
    Vector s(0, 0, 0);
    for(const Index* j = N.first(f); j != N.last(f); ++j)
      s = s + G.A[*j] * std::exp(-CGAL::squared_distance(G.c[f], G.c[*j]) * c - (g[f] - g[*j]).squared_length() * r) * n[*j];
    out[f] = s.squared_length() > 0. ? unit(s) : n[f];
  }
  return out;
}

/// `iterations` vertex updates (Sun et al. 2007) of the points `x` towards the face normals `n`.
inline void update_vertices(const Connectivity& mc, const std::vector<Vector>& n, std::vector<Point>& x,
                            unsigned int iterations)
{
  std::vector<Vector> d(x.size());
  for(unsigned int it = 0; it < iterations; ++it)
  {
    std::fill(d.begin(), d.end(), Vector(0, 0, 0));
    for(std::size_t f = 0; f < mc.number_of_faces(); ++f)
    {
      const auto& t = mc.tri[f];
      const Point c = CGAL::centroid(x[t[0]], x[t[1]], x[t[2]]);
      for(Index v : t) d[v] = d[v] + (n[f] * (c - x[v])) * n[f];
    }
    for(std::size_t v = 0; v < x.size(); ++v)
      if(!mc.border[v] && mc.vertex_faces.size(Index(v)) > 0)
        x[v] = x[v] + d[v] / double(mc.vertex_faces.size(Index(v)));
  }
}

inline void write_points(Mesh& m, const std::vector<Point>& x)
{
  for(Vertex v : vertices(m)) m.point(v) = x[v];
}

struct Bilateral_settings
{
  double sigma_c = 1.;  // times d
  double sigma_s = 0.35;
  unsigned int normal_iterations = 20, vertex_iterations = 10;
};

struct Guided_settings
{
  double radius = 2.;   // times d
  double sigma_s = 1.;  // times d
  double sigma_r = 0.35;
  unsigned int normal_iterations = 20;
  unsigned int vertex_iterations = 10;  // after each normal iteration
};

/// Bilateral normal filtering (Zheng et al. 2011), local scheme.
inline void bilateral_normal_filtering(Mesh& m, const Bilateral_settings& s = Bilateral_settings())
{
  const Connectivity mc(m);
  std::vector<Point> x = points_of(m);
  const Face_geometry G(mc, x);
  const double d = mean_centroid_distance(mc, G);
  std::vector<Vector> n = G.n;
  for(unsigned int it = 0; it < s.normal_iterations; ++it) n = bilateral_iteration(mc, G, n, s.sigma_c * d, s.sigma_s);
  update_vertices(mc, n, x, s.vertex_iterations);
  write_points(m, x);
}

/// Guided normal filtering (Zhang et al. 2015), local scheme.
inline void guided_normal_filtering(Mesh& m, const Guided_settings& s = Guided_settings())
{
  const Connectivity mc(m);
  std::vector<Point> x = points_of(m);
  const Lists N = [&] {
    const Face_geometry G(mc, x);
    return radius_neighbourhoods(mc, G.c, s.radius * mean_centroid_distance(mc, G));
  }();
  for(unsigned int it = 0; it < s.normal_iterations; ++it)
  {
    const Face_geometry G(mc, x);
    const std::vector<Vector> n =
        guided_iteration(N, G, G.n, guidance(mc, G, G.n), s.sigma_s * mean_centroid_distance(mc, G), s.sigma_r);
    update_vertices(mc, n, x, s.vertex_iterations);
  }
  write_points(m, x);
}

} // namespace normal_filtering
} // namespace smf_bench

#endif // SMF_BENCH_NORMAL_FILTERING_H
