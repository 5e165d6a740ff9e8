// Connectivity of the sphere meshes (sphereMesh.h, step 3): the convex hull
// of points on the unit sphere, which is their spherical Delaunay
// triangulation, and the Delaunay edge flips measured on the mapped surface.
#include "sphereMesh.h"
#include "sphereMeshDetail.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dpd {

namespace {

// Hull face: vertices counter-clockwise seen from outside; nb[k] is the face
// across edge (v[k], v[k+1]); 'outside' holds the not-yet-inserted points
// that see this face (each point is listed at exactly one face).
struct Face {
  int v[3];
  int nb[3];
  Vec3 n;        // unit outward normal
  double d;      // plane offset, n . x = d on the face
  bool alive;
  std::vector<int> outside;
};

class Hull {
 public:
  explicit Hull(const Points& x) : x_(x), n_(static_cast<int>(x.cols())) {}

  std::vector<Triangle> build();

 private:
  double dist(const Face& f, int p) const { return f.n.dot(x_.col(p)) - f.d; }
  int addFace(int a, int b, int c);
  void insert(int p);

  const Points& x_;
  const int n_;
  double eps_ = 0.0;             // "strictly outside" threshold (distance)
  std::vector<Face> faces_;
  std::vector<int> pointFace_;   // face whose outside list holds the point, or -1
  std::vector<int> stamp_;       // per face: last point that tested it
  std::vector<char> visible_;    // per face: result of that test
  std::vector<int> startAt_, endAt_;  // per vertex: new face starting/ending there
  std::vector<int> vis_, created_;    // per insertion: visible and new faces
};

int Hull::addFace(int a, int b, int c) {
  Face f;
  f.v[0] = a; f.v[1] = b; f.v[2] = c;
  f.nb[0] = f.nb[1] = f.nb[2] = -1;
  const Vec3 nrm = (x_.col(b) - x_.col(a)).cross(x_.col(c) - x_.col(a));
  const double len = nrm.norm();
  f.n = len > 0.0 ? Vec3(nrm / len) : Vec3::Zero();
  f.d = f.n.dot(x_.col(a));
  f.alive = true;
  faces_.push_back(std::move(f));
  stamp_.push_back(-1);
  visible_.push_back(0);
  return static_cast<int>(faces_.size()) - 1;
}

std::vector<Triangle> Hull::build() {
  if (n_ < 4)
    throw InputError("convexHull: " + std::to_string(n_) + " points, expected at least 4");
  const Vec3 c = x_.rowwise().mean();
  double scale = 0.0;
  for (int i = 0; i < n_; ++i) scale = std::max(scale, (x_.col(i) - c).norm());
  eps_ = 1e-12 * scale;
  faces_.reserve(8 * static_cast<std::size_t>(n_));
  stamp_.reserve(8 * static_cast<std::size_t>(n_));
  visible_.reserve(8 * static_cast<std::size_t>(n_));

  // Initial tetrahedron: two far-apart points, the farthest from their line,
  // the farthest from their plane.
  int i0 = 0, i1 = 0, i2 = 0, i3 = 0;
  double best = -1.0;
  for (int i = 0; i < n_; ++i)
    if ((x_.col(i) - x_.col(i0)).squaredNorm() > best) best = (x_.col(i) - x_.col(i0)).squaredNorm(), i1 = i;
  const Vec3 e = (x_.col(i1) - x_.col(i0)).normalized();
  best = -1.0;
  for (int i = 0; i < n_; ++i) {
    const Vec3 r = x_.col(i) - x_.col(i0);
    const double dd = (r - r.dot(e) * e).squaredNorm();
    if (dd > best) best = dd, i2 = i;
  }
  const Vec3 pn = e.cross(x_.col(i2) - x_.col(i0)).normalized();
  best = -1.0;
  for (int i = 0; i < n_; ++i) {
    const double dd = std::abs(pn.dot(x_.col(i) - x_.col(i0)));
    if (dd > best) best = dd, i3 = i;
  }
  if (!(best > 1e-9 * scale))
    throw InputError("convexHull: all " + std::to_string(n_) + " points are coplanar");
  if (pn.dot(x_.col(i3) - x_.col(i0)) > 0.0) std::swap(i1, i2);  // i3 below (i0,i1,i2)
  // Faces of tetrahedron (a,b,c,d) with d below abc, and their neighbours.
  addFace(i0, i1, i2);  // 0
  addFace(i0, i3, i1);  // 1
  addFace(i1, i3, i2);  // 2
  addFace(i2, i3, i0);  // 3
  const int nb[4][3] = {{1, 2, 3}, {3, 2, 0}, {1, 3, 0}, {2, 1, 0}};
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) faces_[f].nb[k] = nb[f][k];

  pointFace_.assign(n_, -1);
  for (int p = 0; p < n_; ++p) {
    if (p == i0 || p == i1 || p == i2 || p == i3) continue;
    int bf = -1;
    double bd = eps_;
    for (int f = 0; f < 4; ++f)
      if (dist(faces_[f], p) > bd) bd = dist(faces_[f], p), bf = f;
    if (bf >= 0) faces_[bf].outside.push_back(p), pointFace_[p] = bf;
  }

  // Insert in a fixed pseudo-random order (splitmix64-driven Fisher-Yates,
  // identical on every platform), which keeps the expected cost O(N log N)
  // even for ordered inputs such as the Fibonacci spiral.
  std::vector<int> order(n_);
  for (int i = 0; i < n_; ++i) order[i] = i;
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  for (int i = n_ - 1; i > 0; --i) {
    s += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    std::swap(order[i], order[z % static_cast<std::uint64_t>(i + 1)]);
  }
  startAt_.assign(n_, -1);
  endAt_.assign(n_, -1);
  for (int p : order)
    if (pointFace_[p] >= 0) insert(p);

  std::vector<Triangle> tri;
  for (const Face& f : faces_)
    if (f.alive) tri.push_back({f.v[0], f.v[1], f.v[2]});
  return tri;
}

void Hull::insert(int p) {
  // Faces visible from p: flood fill from the face p is listed at.
  std::vector<int>& vis = vis_;
  vis.assign(1, pointFace_[p]);
  stamp_[vis[0]] = p;
  visible_[vis[0]] = 1;
  for (std::size_t q = 0; q < vis.size(); ++q) {
    for (int g : faces_[vis[q]].nb) {
      if (stamp_[g] == p) continue;
      stamp_[g] = p;
      visible_[g] = dist(faces_[g], p) > eps_;
      if (visible_[g]) vis.push_back(g);
    }
  }
  // Horizon edges -> new faces (a, b, p), linked to the kept face across (a, b).
  std::vector<int>& created = created_;
  created.clear();
  for (int f : vis) {
    for (int k = 0; k < 3; ++k) {
      const int g = faces_[f].nb[k];
      if (visible_[g] && stamp_[g] == p) continue;
      const int a = faces_[f].v[k], b = faces_[f].v[(k + 1) % 3];
      const int nf = addFace(a, b, p);
      faces_[nf].nb[0] = g;
      for (int& m : faces_[g].nb)
        if (m == f) m = nf;
      if (startAt_[a] >= 0 || endAt_[b] >= 0)
        throw std::logic_error("convexHull: horizon is not a simple loop (round-off)");
      startAt_[a] = nf;
      endAt_[b] = nf;
      created.push_back(nf);
    }
  }
  for (int nf : created) {
    Face& f = faces_[nf];
    f.nb[1] = startAt_[f.v[1]];  // twin of (b, p) is (p, b): in the face (b, c, p)
    f.nb[2] = endAt_[f.v[0]];    // twin of (p, a) is (a, p): in the face (z, a, p)
  }
  for (int nf : created) startAt_[faces_[nf].v[0]] = endAt_[faces_[nf].v[1]] = -1;

  // Hand the outside points of the removed faces to the new faces.
  for (int f : vis) {
    faces_[f].alive = false;
    for (int q : faces_[f].outside) {
      if (q == p) continue;
      int bf = -1;
      double bd = eps_;
      for (int nf : created) {
        const double dd = dist(faces_[nf], q);
        if (dd > bd) bd = dd, bf = nf;
      }
      pointFace_[q] = bf;
      if (bf >= 0) faces_[bf].outside.push_back(q);
    }
    std::vector<int>().swap(faces_[f].outside);
  }
  pointFace_[p] = -1;
}

inline std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

}  // namespace

std::vector<Triangle> convexHull(const Points& x) { return Hull(x).build(); }

namespace detail {

// Delaunay edge flips on the surface: edge (a, b) of triangles (a, b, c) and
// (b, a, d) becomes (c, d) when the angles at c and d sum to more than pi,
// unless (c, d) is already an edge or a new triangle would fold over.
// Edges are visited in ascending order, passes repeated until none flips.
void flipToDelaunay(TriMesh& m) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> edges;
  edges.reserve(3 * m.tri.size());
  for (int t = 0; t < m.numTriangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      auto ins = edges.emplace(edgeKey(m.tri[t][k], m.tri[t][(k + 1) % 3]), std::array<int, 2>{t, -1});
      if (!ins.second) ins.first->second[1] = t;
    }
  std::vector<std::uint64_t> keys;
  auto angle = [&](int p, int a, int b) {
    const Vec3 e = m.x.col(a) - m.x.col(p), g = m.x.col(b) - m.x.col(p);
    return std::atan2(e.cross(g).norm(), e.dot(g));
  };
  auto third = [&](int t, int a, int b) {
    for (int v : m.tri[t])
      if (v != a && v != b) return v;
    return -1;
  };
  for (int pass = 0; pass < 100; ++pass) {
    keys.clear();
    for (const auto& e : edges) keys.push_back(e.first);
    std::sort(keys.begin(), keys.end());
    int flips = 0;
    for (std::uint64_t key : keys) {
      auto it = edges.find(key);
      if (it == edges.end()) continue;
      int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      int t1 = it->second[0], t2 = it->second[1];
      const Triangle& tr = m.tri[t1];
      const int ka = tr[0] == a ? 0 : (tr[1] == a ? 1 : 2);
      if (tr[(ka + 1) % 3] != b) std::swap(t1, t2);  // t1 = (a, b, c), t2 = (b, a, d)
      const int c = third(t1, a, b), d = third(t2, a, b);
      if (angle(c, a, b) + angle(d, a, b) <= M_PI * (1.0 + 1e-12)) continue;
      if (edges.count(edgeKey(c, d))) continue;
      const Vec3 xa = m.x.col(a), xb = m.x.col(b), xc = m.x.col(c), xd = m.x.col(d);
      const Vec3 nOld = (xb - xa).cross(xc - xa) + (xa - xb).cross(xd - xb);
      if ((xa - xc).cross(xd - xc).dot(nOld) <= 0.0 || (xb - xd).cross(xc - xd).dot(nOld) <= 0.0)
        continue;
      m.tri[t1] = {c, a, d};
      m.tri[t2] = {d, b, c};
      edges.erase(it);
      edges.emplace(edgeKey(c, d), std::array<int, 2>{t1, t2});
      for (int& t : edges[edgeKey(a, d)]) if (t == t2) t = t1;
      for (int& t : edges[edgeKey(b, c)]) if (t == t1) t = t2;
      ++flips;
    }
    if (flips == 0) break;
  }
}

}  // namespace detail

}  // namespace dpd
