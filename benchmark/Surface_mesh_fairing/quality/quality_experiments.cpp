// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quality experiments of issue 4 (paper Fig. 1, 5, 6, 7, 9, 10) and the
// comparison with peer smoothers. Run by run_quality_experiments.sh.
//
// usage: quality_experiments --out DIR [--meshes DIR] [--data DIR] [--only a,b,...]
//   experiments: saddle vase bunny horse open_scan face_scan histograms diagnosis
// Writes per experiment DIR/<name>.md, DIR/<name>*.csv, then merges every
// fragment present into DIR/summary.md and DIR/targets.md. Meshes to render
// go to the --meshes folder, listed in <meshes>/renders.txt.
#include <smf_quality/guarded_curvature_traits.h>
#include <smf_quality/metrics.h>
#include <smf_quality/peers.h>
#include <smf_test/meshes.h>

#include <CGAL/Surface_mesh_fairing/fair_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace SMF = CGAL::Surface_mesh_fairing;
using smf_quality::Flat_mesh;
using smf_quality::Mesh;
using smf_quality::Metrics;
using smf_quality::Peer;
using smf_quality::Reference;
typedef std::chrono::steady_clock Clock;

// The paper's parameters for every experiment.
constexpr double paper_lambda = 0.1;
constexpr double paper_lambda_u = 0.01;

struct Options
{
  std::string out = "results";
  std::string meshes = "quality_meshes";
  std::string data = SMF_DEFAULT_MESH_DIR;  // ../shared/data/meshes beside the repository
  std::set<std::string> only;
  bool selected(const std::string& name) const { return only.empty() || only.count(name) > 0; }
} opt;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

bool file_exists(const std::string& p) { return std::ifstream(p).good(); }

bool load(const std::string& path, Mesh& m)
{
  if(!file_exists(path)) return false;
  m.clear();
  return CGAL::IO::read_polygon_mesh(path, m) && CGAL::is_triangle_mesh(m) && num_faces(m) > 0;
}

std::string data_mesh(const std::string& name)
{
  const std::string p = opt.data + "/" + name;
  return file_exists(p) ? p : std::string();
}

std::string cgal_mesh(const std::string& name)
{
  const std::string p = CGAL::data_file_path("meshes/" + name);
  return file_exists(p) ? p : std::string();
}

std::string fmt(double v, int prec = 3)
{
  if(!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

std::string fixed(double v, int prec)
{
  if(!std::isfinite(v)) return "—";
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

// ---------------------------------------------------------------- rendering

std::vector<std::string> render_list;

// `view`: f3d options that frame the object, written after the file name in renders.txt.
void save_for_render(const Mesh& m, const std::string& name, const std::string& view = "")
{
  const std::string ply = opt.meshes + "/" + name + ".ply";
  if(!CGAL::IO::write_polygon_mesh(ply, m, CGAL::parameters::stream_precision(10)))
  {
    std::cerr << "cannot write " << ply << "\n";
    return;
  }
  render_list.push_back(name + " " + ply + (view.empty() ? std::string() : " " + view));
}

// ---------------------------------------------------------------- fairing

struct Recorder
{
  std::vector<SMF::Iteration_report> reports;
  void after_iteration(const SMF::Iteration_report& r) { reports.push_back(r); }
};

struct Fair_setting
{
  double lambda = paper_lambda;
  double lambda_u = paper_lambda_u;
  bool has_schedule = false;  // false: the package default
  SMF::Fairing_schedule schedule;
  bool has_guard = false;     // diagnosis only: smf_quality::Guarded_curvature_traits
  smf_quality::Guard guard = smf_quality::Guard::NONE;
  double guard_fraction = 0.5;
  int safety = -1;            // CGAL's use_safety_constraints: -1 package default, 0 false, 1 true
  bool emulated_fold_guard = false;  // diagnosis only, see fair_emulated_fold_guard()

  std::string label() const
  {
    std::ostringstream os;
    os << "λ=" << lambda << " λu=" << lambda_u << " schedule ";
    if(has_schedule) os << "{" << schedule.curvature_iterations << "," << schedule.irregularity_iterations << "}";
    else os << "default";
    if(has_guard) os << ", " << smf_quality::guard_name(guard, guard_fraction);
    if(safety >= 0) os << ", use_safety_constraints " << (safety ? "true" : "false");
    if(emulated_fold_guard) os << ", emulated fold guard";
    return os.str();
  }
};

struct Fair_result
{
  Mesh mesh;
  SMF::Fairing_statistics stats;
  double seconds = 0.;
  std::vector<SMF::Iteration_report> history;
  std::size_t emulated_undone = 0;
};

template <typename NP>
SMF::Fairing_statistics fair_with_visitor(Mesh& m, const NP& np, Recorder* rec)
{
  return rec ? SMF::fair_mesh(m, np.visitor(std::ref(*rec))) : SMF::fair_mesh(m, np);
}

template <typename NP>
SMF::Fairing_statistics fair_with_traits(Mesh& m, const NP& np, const Fair_setting& s, Recorder* rec)
{
  if(s.has_guard)
    return fair_with_visitor(
        m, np.curvature_traits(smf_quality::Guarded_curvature_traits(s.guard, s.guard_fraction)), rec);
  return fair_with_visitor(m, np, rec);
}

template <typename NP>
SMF::Fairing_statistics fair_with_schedule(Mesh& m, const NP& np, const Fair_setting& s, Recorder* rec)
{
  if(s.has_schedule) return fair_with_traits(m, np.fairing_schedule(s.schedule), s, rec);
  return fair_with_traits(m, np, s, rec);
}

Fair_result fair_emulated_fold_guard(const Mesh& input, unsigned int k, const Fair_setting& s);

// fair_mesh at the given setting; parameters not in the setting keep the package defaults.
Fair_result fair(const Mesh& input, unsigned int k, const Fair_setting& s = Fair_setting(), bool record = false)
{
  if(s.emulated_fold_guard) return fair_emulated_fold_guard(input, k, s);
  Fair_result r;
  r.mesh = input;
  Recorder rec;
  const auto np = SMF::parameters::number_of_iterations(k)
                      .curvature_diffusion_rate(s.lambda)
                      .irregularity_diffusion_rate(s.lambda_u);
  const Clock::time_point t0 = Clock::now();
  Recorder* rp = record ? &rec : nullptr;
  if(s.safety >= 0)
    r.stats = fair_with_schedule(r.mesh, np.use_safety_constraints(s.safety == 1), s, rp);
  else
    r.stats = fair_with_schedule(r.mesh, np, s, rp);
  r.seconds = since(t0);
  r.history = rec.reports;
  return r;
}

// The parameter options of the manual (section "Choosing parameters"): for
// noisy input at the paper's iteration counts, and for the regularity of
// clean scans. Safety and schedule stay the package defaults.
struct Documented_option
{
  std::string name;
  Fair_setting setting;
};
Documented_option noise_option()
{
  Fair_setting s;
  s.lambda = 0.3;
  s.lambda_u = 0.1;
  return {"option for noise (λ=0.3, λu=0.1)", s};
}
Documented_option regularity_option()
{
  Fair_setting s;
  s.lambda_u = 0.1;
  return {"option for regularity (λu=0.1)", s};
}

// Diagnosis of a proposal for the engine, through the public API only: one
// iteration per call, criteria alternating as the schedule {1,1} (a call with
// {1,0}, then one with {0,1}), use_safety_constraints(false), and after each
// call the moves that *create* a fold are undone: a face whose normal agreed
// with the mean normal of the faces around it at x^k and disagrees at x^{k+1}
// sends its moved vertices back, repeated until none. Faces folded at x^k may
// unfold. (Jacobi sweeps keep no state between iterations, so without the undo
// this equals one call of k iterations: checked by hand on the horse and the range scan.)
Fair_result fair_emulated_fold_guard(const Mesh& input, unsigned int k, const Fair_setting& s)
{
  Fair_result r;
  r.mesh = input;
  const Flat_mesh conn = smf_quality::flatten(input);
  std::vector<std::vector<std::size_t> > vf(conn.p.size());
  for(std::size_t f = 0; f < conn.f.size(); ++f)
    for(int i = 0; i < 3; ++i) vf[conn.f[f][i]].push_back(f);
  std::size_t undone = 0;
  const Clock::time_point t0 = Clock::now();
  for(unsigned int it = 0; it < k; ++it)
  {
    const std::vector<smf_quality::Point> before = smf_test::positions(r.mesh);
    SMF::Fairing_schedule one;
    one.curvature_iterations = it % 2 == 0 ? 1 : 0;
    one.irregularity_iterations = it % 2 == 0 ? 0 : 1;
    const auto np = SMF::parameters::number_of_iterations(1)
                        .use_safety_constraints(false)
                        .curvature_diffusion_rate(s.lambda)
                        .irregularity_diffusion_rate(s.lambda_u)
                        .fairing_schedule(one);
    const SMF::Fairing_statistics st = SMF::fair_mesh(r.mesh, np);
    r.stats.number_of_no_admissible_root_moves += st.number_of_no_admissible_root_moves;
    const Flat_mesh B = smf_quality::with_positions(conn, before);
    std::vector<smf_quality::Vector> nb(conn.f.size()), N(conn.f.size(), smf_quality::Vector(0, 0, 0));
    for(std::size_t f = 0; f < conn.f.size(); ++f) nb[f] = B.face_normal(f);
    for(std::size_t f = 0; f < conn.f.size(); ++f)
      for(int i = 0; i < 3; ++i)
        for(std::size_t g : vf[conn.f[f][i]]) N[f] = N[f] + nb[g];
    std::vector<smf_quality::Point> after = smf_test::positions(r.mesh);
    for(int pass = 0; pass < 50; ++pass)
    {
      const Flat_mesh A = smf_quality::with_positions(conn, after);
      bool any = false;
      for(std::size_t f = 0; f < conn.f.size(); ++f)
        if(nb[f] * N[f] > 0. && !(A.face_normal(f) * N[f] > 0.))
          for(int i = 0; i < 3; ++i)
          {
            const std::size_t v = conn.f[f][i];
            if(after[v] != before[v]) { after[v] = before[v]; ++undone; any = true; }
          }
      if(!any) break;
    }
    std::size_t i = 0;
    for(auto v : vertices(r.mesh)) r.mesh.point(v) = after[i++];
  }
  r.seconds = since(t0);
  r.stats.number_of_iterations = k;
  r.emulated_undone = undone;
  return r;
}

template <typename S>
auto undone_impl(const S& s, int) -> decltype(s.number_of_shortened_moves, std::string())
{
  return std::to_string(s.number_of_shortened_moves) + " / " + std::to_string(s.number_of_reverted_moves);
}
template <typename S>
std::string undone_impl(const S&, long)
{
  return "n/a";
}
std::string undone_moves(const Fair_result& r)
{
  return r.emulated_undone ? "0 / " + std::to_string(r.emulated_undone) : undone_impl(r.stats, 0);
}

Flat_mesh flat_like(const Flat_mesh& connectivity, const Mesh& m)
{
  return smf_quality::with_positions(connectivity, smf_test::positions(m));
}

// ---------------------------------------------------------------- tables

struct Row
{
  std::string method;
  std::string setting;
  std::string iterations;
  double seconds = 0.;
  Metrics m;
};

const char* md_header =
    "| method | iterations | time s | mean d/E | max d/E | Hausdorff/E | normal err ° | volume ratio | "
    "area ratio | boundary ratio | edge CV | <20° % | flipped (at boundary) | new folds | K agr | H agr | shape agr |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";

std::string md_row(const Row& r)
{
  const Metrics& m = r.m;
  std::ostringstream os;
  os << "| " << r.method << " | " << r.iterations << " | " << fixed(r.seconds, 2) << " | " << fixed(m.mean_distance, 4)
     << " | " << fixed(m.max_distance, 3) << " | " << fixed(m.hausdorff, 3) << " | " << fixed(m.normal_error_deg, 2)
     << " | " << (m.closed ? fixed(m.volume_ratio, 5) : std::string("—")) << " | " << fixed(m.area_ratio, 4) << " | "
     << (m.closed ? std::string("—") : fixed(m.boundary_length_ratio, 4)) << " | " << fixed(m.edge_cv, 3) << " | "
     << fixed(100. * m.thin_share, 1) << " | " << m.flipped_faces
     << (m.closed ? std::string() : " (" + std::to_string(m.flipped_boundary_faces) + ")") << " | " << m.new_folds
     << " | " << fixed(m.K_agreement, 3) << " | "
     << fixed(m.H_agreement, 3) << " | " << fixed(m.shape_agreement, 3) << " |\n";
  return os.str();
}

const char* csv_header =
    "set,method,setting,iterations,seconds,mean_dist,max_dist,hausdorff,normal_error_deg,volume_ratio,area_ratio,"
    "boundary_length_ratio,edge_cv,thin_share,flipped,flipped_boundary,new_folds,K_agreement,H_agreement,shape_agreement,K_salient,H_salient\n";

std::string csv_row(const std::string& set, const Row& r)
{
  const Metrics& m = r.m;
  std::ostringstream os;
  os << std::setprecision(8) << set << ",\"" << r.method << "\",\"" << r.setting << "\",\"" << r.iterations << "\","
     << r.seconds << "," << m.mean_distance << "," << m.max_distance << "," << m.hausdorff << ","
     << m.normal_error_deg << "," << m.volume_ratio << "," << m.area_ratio << "," << m.boundary_length_ratio << ","
     << m.edge_cv << "," << m.thin_share << "," << m.flipped_faces << "," << m.flipped_boundary_faces << "," << m.new_folds << "," << m.K_agreement << ","
     << m.H_agreement << "," << m.shape_agreement << "," << m.K_salient << "," << m.H_salient << "\n";
  return os.str();
}

void write_table(const std::string& set, const std::string& title, const std::string& note,
                 const std::vector<Row>& rows, std::ostream& md)
{
  md << "### " << title << "\n\n" << note << "\n\n" << md_header;
  for(const Row& r : rows) md << md_row(r);
  md << "\n";
  std::ofstream csv(opt.out + "/" + set + ".csv");
  csv << csv_header;
  for(const Row& r : rows) csv << csv_row(set, r);
}

// ---------------------------------------------------------------- targets

struct Target
{
  std::string set, config, target, value, threshold;
  bool met;
};

void write_targets(const std::string& set, const std::vector<Target>& t)
{
  std::ofstream os(opt.out + "/" + set + ".targets.csv");
  for(const Target& x : t)
    os << x.set << "\t" << x.config << "\t" << x.target << "\t" << x.value << "\t" << x.threshold << "\t" << (x.met ? "met" : "MISSED")
       << "\n";
}

// The checks of issue 4 on the primary fair_mesh row; `peers` are the peers at their best count.
std::vector<Target> check_targets(const std::string& set, const Row& fairrow, const Row& input,
                                  const std::vector<Row>& peers, const std::string& config = "package defaults")
{
  std::vector<Target> t;
  struct Adder
  {
    std::vector<Target>& t;
    std::string config;
    void push_back(Target x)
    {
      x.config = config;
      t.push_back(x);
    }
  } add{t, config};
  const Metrics& m = fairrow.m;
  const std::string who = fairrow.method + " " + fairrow.iterations;
  if(!peers.empty())
  {
    const Row* bd = &peers[0];
    const Row* bn = &peers[0];
    for(const Row& p : peers)
    {
      if(p.m.mean_distance < bd->m.mean_distance) bd = &p;
      if(p.m.normal_error_deg < bn->m.normal_error_deg) bn = &p;
    }
    add.push_back({set, "", "mean vertex-to-surface distance below every peer's best (" + who + ")",
                 fixed(m.mean_distance, 4) + " E", "< " + fixed(bd->m.mean_distance, 4) + " E (" + bd->method + " " +
                     bd->iterations + ")",
                 m.mean_distance < bd->m.mean_distance});
    add.push_back({set, "", "normal error within 10 % of the best peer", fixed(m.normal_error_deg, 2) + "°",
                 "≤ " + fixed(1.1 * bn->m.normal_error_deg, 2) + "° (1.1 × " + bn->method + " " + bn->iterations + ")",
                 m.normal_error_deg <= 1.1 * bn->m.normal_error_deg});
  }
  if(m.closed)
    add.push_back({set, "", "volume change (vs reference)", fixed(100. * (m.volume_ratio - 1.), 3) + " %", "abs(Δ) < 0.1 %",
                 std::abs(m.volume_ratio - 1.) < 1e-3});
  else
    add.push_back({set, "", "area change (vs reference)", fixed(100. * (m.area_ratio - 1.), 3) + " %", "abs(Δ) < 1 %",
                 std::abs(m.area_ratio - 1.) < 1e-2});
  add.push_back({set, "", "edge-length CV better than the input", fixed(m.edge_cv, 3),
               "< " + fixed(input.m.edge_cv, 3) + " (input; reference " + fixed(m.edge_cv_reference, 3) + ")",
               m.edge_cv < input.m.edge_cv});
  add.push_back({set, "", "share of triangles < 20° better than the input", fixed(100. * m.thin_share, 1) + " %",
               "< " + fixed(100. * input.m.thin_share, 1) + " % (input; reference " +
                   fixed(100. * m.thin_share_reference, 1) + " %)",
               m.thin_share < input.m.thin_share});
  add.push_back({set, "", "no flipped face (normal · reference normal < 0)",
               std::to_string(m.flipped_faces) + " (" + std::to_string(m.flipped_boundary_faces) + " at the boundary, " +
                   std::to_string(m.flipped_creased_faces) + " at creases of the reference)",
               "0 (input " + std::to_string(input.m.flipped_faces) + ")", m.flipped_faces == 0});
  add.push_back({set, "", "no new fold (face against its neighbours' mean normal; information)",
               std::to_string(m.new_folds), "0 (input " + std::to_string(input.m.new_folds) + ")", m.new_folds == 0});
  add.push_back({set, "", "shape-class agreement at salient vertices", fixed(m.shape_agreement, 3),
               "≥ 0.95 (K " + fixed(m.K_agreement, 3) + " / " + std::to_string(m.K_salient) + ", H " +
                   fixed(m.H_agreement, 3) + " / " + std::to_string(m.H_salient) + ")",
               m.shape_agreement >= 0.95});
  return t;
}

// ---------------------------------------------------------------- peers

const std::vector<unsigned int> full_grid = {1, 2, 5, 10, 20, 50, 100};
const std::vector<unsigned int> short_grid = {1, 2, 5, 10, 20};
const std::vector<unsigned int> fair_grid = {5, 10, 20, 50, 100, 200, 500};
// smooth_shape re-factorises a sparse system each iteration: its grid is cut on big meshes.
constexpr std::size_t big_mesh = 20000;
// time = 0.01 E_avg^2 (see peers.h): on the noisy bunny 0.003-0.1 E^2 all reach
// about the same best distance; larger steps are dominated by CGAL's volume rescaling.
constexpr double smooth_shape_time = 0.01;

std::vector<Peer> make_peers(double E)
{
  std::vector<Peer> p = {smf_quality::taubin_peer(0.5, -0.53), smf_quality::laplacian_peer(0.5),
                         smf_quality::smooth_shape_peer(smooth_shape_time, E),
                         smf_quality::tangential_relaxation_peer()};
#ifdef SMF_QUALITY_WITH_OPENMESH
  p.push_back(smf_quality::openmesh_peer(false));
  p.push_back(smf_quality::openmesh_peer(true));
#endif
  return p;
}

struct Grid_point
{
  unsigned int n;
  double seconds;
  Metrics m;
};

std::vector<unsigned int> grid_for(const Peer& p, std::size_t nv)
{
  return (p.restart && nv > big_mesh) ? short_grid : full_grid;
}

// Runs a peer over its grid; returns the grid and keeps the mesh of the best count.
std::vector<Grid_point> run_grid(const Peer& p, const Mesh& noisy, const Reference& ref, Mesh& best_mesh,
                                 std::size_t& best_index)
{
  const Flat_mesh& conn = ref.mesh();
  const std::vector<unsigned int> grid = grid_for(p, num_vertices(noisy));
  std::vector<Grid_point> out;
  Mesh m = noisy;
  unsigned int done = 0;
  double elapsed = 0.;
  best_index = 0;
  for(unsigned int n : grid)
  {
    if(p.restart)
    {
      m = noisy;
      const Clock::time_point t0 = Clock::now();
      p.apply(m, n);
      elapsed = since(t0);
    }
    else
    {
      const Clock::time_point t0 = Clock::now();
      p.apply(m, n - done);
      elapsed += since(t0);
      done = n;
    }
    out.push_back({n, elapsed, ref.evaluate(flat_like(conn, m))});
    if(out.back().m.mean_distance < out[best_index].m.mean_distance || out.size() == 1)
    {
      best_index = out.size() - 1;
      best_mesh = m;
    }
  }
  return out;
}

void write_grid_csv(std::ofstream& csv, const std::string& set, const std::string& method,
                    const std::vector<Grid_point>& g)
{
  for(const Grid_point& x : g)
    csv << set << "," << method << "," << x.n << "," << x.seconds << "," << x.m.mean_distance << ","
        << x.m.normal_error_deg << "," << x.m.hausdorff << "," << x.m.edge_cv << "," << x.m.thin_share << ","
        << x.m.flipped_faces << "," << x.m.volume_ratio << "," << x.m.area_ratio << "," << x.m.shape_agreement << "\n";
}

void write_min_angle_csv(const std::string& file, const std::vector<std::pair<std::string, Metrics> >& cols,
                         const Metrics& reference_like)
{
  (void)reference_like;
  std::ofstream os(file);
  os << "bin_deg";
  for(const auto& c : cols) os << "," << c.first;
  os << "\n";
  for(int b = 0; b < 12; ++b)
  {
    os << 5 * b + 2.5;
    for(const auto& c : cols)
      os << "," << double(c.second.min_angle_histogram[b]) / double(std::max<std::size_t>(1, c.second.faces));
    os << "\n";
  }
}

// ---------------------------------------------------------------- one denoising set

struct Set_spec
{
  std::string name;         // file stem
  std::string title;
  Mesh clean;
  double sigma_rel;         // noise sigma / E_avg
  unsigned int seed;
  std::vector<unsigned int> fair_counts;  // the paper's counts (and a few more)
  unsigned int primary;     // the count the targets are checked at
  std::string view;  // f3d options for the renders
  std::string note;
};

struct Set_result
{
  Mesh noisy;
  Mesh unsafe;  // fair_mesh at the primary count with use_safety_constraints(false)
  std::map<unsigned int, Fair_result> fair;
  Row input_row;
};

Set_result denoising_set(const Set_spec& s, std::ostream& md)
{
  std::cout << "== " << s.name << ": " << num_vertices(s.clean) << " vertices, " << num_faces(s.clean)
            << " faces" << std::endl;
  Set_result res;
  const double E = smf_test::mean_edge_length(s.clean);
  res.noisy = s.clean;
  smf_test::add_noise(res.noisy, s.sigma_rel * E, s.seed);
  const Flat_mesh conn = smf_quality::flatten(s.clean);
  const Reference ref(conn);

  std::vector<Row> rows;
  Row ref_row{"reference (clean)", "", "—", 0., ref.evaluate(conn)};
  rows.push_back(ref_row);
  res.input_row = Row{"noisy input", "σ=" + fmt(s.sigma_rel) + " E, seed " + std::to_string(s.seed), "—", 0.,
                      ref.evaluate(flat_like(conn, res.noisy))};
  rows.push_back(res.input_row);

  std::ofstream grid(opt.out + "/" + s.name + "_grid.csv");
  grid << "set,method,iterations,seconds,mean_dist,normal_error_deg,hausdorff,edge_cv,thin_share,flipped,"
          "volume_ratio,area_ratio,shape_agreement\n";

  // fair_mesh at the paper's counts
  Row primary_row;
  std::vector<Grid_point> fair_points;
  for(unsigned int k : s.fair_counts)
  {
    Fair_result fr = fair(res.noisy, k);
    Row r{"fair_mesh", Fair_setting().label(), std::to_string(k), fr.seconds,
          ref.evaluate(flat_like(conn, fr.mesh))};
    std::cout << "  fair_mesh " << k << " it: " << fr.seconds << " s, d/E " << r.m.mean_distance
              << ", no-root moves " << fr.stats.number_of_no_admissible_root_moves << ", degenerate "
              << fr.stats.number_of_degenerate_moves << std::endl;
    fair_points.push_back({k, fr.seconds, r.m});
    rows.push_back(r);
    if(k == s.primary) primary_row = r;
    res.fair.emplace(k, std::move(fr));
  }
  // the primary count without the core's flip undo (the paper as printed)
  Row unsafe_row;
  {
    Fair_setting off;
    off.safety = 0;
    Fair_result fr = fair(res.noisy, s.primary, off);
    unsafe_row = Row{"fair_mesh, use_safety_constraints(false)", off.label(), std::to_string(s.primary), fr.seconds,
                     ref.evaluate(flat_like(conn, fr.mesh))};
    rows.push_back(unsafe_row);
    res.unsafe = std::move(fr.mesh);
  }
  const Documented_option option = noise_option();
  const Fair_result option_result = fair(res.noisy, s.primary, option.setting);
  const Row option_row{"fair_mesh, " + option.name, option.setting.label(), std::to_string(s.primary),
                       option_result.seconds, ref.evaluate(flat_like(conn, option_result.mesh))};
  rows.push_back(option_row);
  // fair_mesh over a grid of counts too (its own best count, for information)
  {
    Grid_point best{0, 0., Metrics()};
    best.m.mean_distance = HUGE_VAL;
    for(unsigned int k : fair_grid)
    {
      const bool known = std::find(s.fair_counts.begin(), s.fair_counts.end(), k) != s.fair_counts.end();
      if(!known)
      {
        Fair_result fr = fair(res.noisy, k);
        fair_points.push_back({k, fr.seconds, ref.evaluate(flat_like(conn, fr.mesh))});
      }
    }
    std::sort(fair_points.begin(), fair_points.end(),
              [](const Grid_point& a, const Grid_point& b) { return a.n < b.n; });
    std::ostringstream grid_text;
    for(std::size_t i = 0; i < fair_points.size(); ++i)
    {
      grid_text << (i ? "," : "") << fair_points[i].n;
      if(fair_points[i].m.mean_distance < best.m.mean_distance) best = fair_points[i];
    }
    rows.push_back(Row{"fair_mesh, its best count (not the paper's)", Fair_setting().label(),
                       std::to_string(best.n) + " (best of " + grid_text.str() + ")", best.seconds, best.m});
  }
  write_grid_csv(grid, s.name, "fair_mesh", fair_points);

  // peers at their best count
  std::vector<Row> peer_rows;
  Mesh overall_best;
  double overall_best_d = HUGE_VAL;
  std::string overall_best_name;
  for(const Peer& p : make_peers(E))
  {
    Mesh best;
    std::size_t bi = 0;
    const Clock::time_point t0 = Clock::now();
    const std::vector<Grid_point> g = run_grid(p, res.noisy, ref, best, bi);
    std::cout << "  " << p.name << ": best " << g[bi].n << " it, d/E " << g[bi].m.mean_distance << " ("
              << since(t0) << " s for the grid)" << std::endl;
    write_grid_csv(grid, s.name, p.name, g);
    std::ostringstream grid_text;
    for(std::size_t i = 0; i < g.size(); ++i) grid_text << (i ? "," : "") << g[i].n;
    Row r{p.name, p.setting, std::to_string(g[bi].n) + " (best of " + grid_text.str() + ")", g[bi].seconds,
          g[bi].m};
    peer_rows.push_back(r);
    rows.push_back(r);
    if(g[bi].m.mean_distance < overall_best_d)
    {
      overall_best_d = g[bi].m.mean_distance;
      overall_best = best;
      overall_best_name = p.name;
    }
  }

  std::ostringstream note;
  note << s.note << " Gaussian noise σ = " << s.sigma_rel << " E_avg per vertex and coordinate (seed " << s.seed
       << "), E_avg = " << fmt(E, 4) << ". Distances relative to the clean mesh's E_avg; metrics against the clean mesh. "
       << "fair_mesh at λ = 0.1, λu = 0.01, default schedule; peers at their best iteration count (smallest mean "
          "distance) of the grid shown.";
  write_table(s.name, s.title, note.str(), rows, md);

  std::vector<std::pair<std::string, Metrics> > cols = {{"reference", ref_row.m}, {"noisy", res.input_row.m},
                                                        {"fair_mesh_" + std::to_string(s.primary), primary_row.m}};
  for(const Row& r : peer_rows) cols.push_back({r.method, r.m});
  write_min_angle_csv(opt.out + "/" + s.name + "_minangle.csv", cols, ref_row.m);

  std::vector<Target> targets = check_targets(s.title, primary_row, res.input_row, peer_rows);
  for(const Target& x : check_targets(s.title, unsafe_row, res.input_row, peer_rows, "use_safety_constraints(false)"))
    targets.push_back(x);
  for(const Target& x : check_targets(s.title, option_row, res.input_row, peer_rows, option.name))
    targets.push_back(x);
  write_targets(s.name, targets);

  save_for_render(s.clean, s.name + "_0_clean", s.view);
  save_for_render(res.noisy, s.name + "_1_noisy", s.view);
  save_for_render(res.fair.at(s.primary).mesh, s.name + "_2_fair" + std::to_string(s.primary), s.view);
  save_for_render(res.unsafe, s.name + "_2_fair" + std::to_string(s.primary) + "_no_safety", s.view);
  std::string peer_stem = overall_best_name;
  std::replace(peer_stem.begin(), peer_stem.end(), ' ', '_');
  save_for_render(overall_best, s.name + "_3_best_peer_" + peer_stem, s.view);
  return res;
}

// ---------------------------------------------------------------- generators

// A vase: a closed solid of revolution, the icosphere mapped radially.
Mesh make_vase(unsigned int levels)
{
  Mesh m = smf_test::make_sphere(levels, 1.);
  for(auto v : vertices(m))
  {
    const smf_test::Point p = m.point(v);
    const double z = p.z(), rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double r = std::sqrt(std::max(0., 1. - std::pow(z, 8))) * (0.62 + 0.3 * std::cos(3.4 * (z + 0.4)));
    const double s = rho > 0. ? r / rho : 0.;
    m.point(v) = smf_test::Point(s * p.x(), s * p.y(), 1.6 * z);
  }
  return m;
}

// ---------------------------------------------------------------- experiments

void saddle(std::ostream& md)
{
  Set_spec s;
  s.name = "saddle";
  s.title = "Saddle z = x² − y², σ = 2 E_avg (Fig. 5)";
  s.clean = smf_test::make_patch(40, [](double x, double y) { return x * x - y * y; });
  s.sigma_rel = 2.;
  s.seed = 1;
  s.fair_counts = {150, 600};
  s.primary = 150;
  s.view = "--up=+Z --camera-azimuth-angle=30 --camera-elevation-angle=35";
  s.note = "Open 41×41 grid patch over [−1,1]², boundary faired as a curve by fair_mesh, fixed for the peers.";
  Set_result r = denoising_set(s, md);

  // Fig. 5: H_avg and U_avg against the iteration, one long run.
  Fair_setting off;
  off.safety = 0;
  const Fair_result hist = fair(r.noisy, 600, Fair_setting(), true), hist_off = fair(r.noisy, 600, off, true);
  {
    std::ofstream os(opt.out + "/saddle_history.csv");
    os << "iteration,criterion,H_avg,U_avg,average_move,H_avg_no_safety,U_avg_no_safety,average_move_no_safety\n";
    for(std::size_t i = 0; i < hist.history.size(); ++i)
    {
      const auto& h = hist.history[i];
      os << h.iteration << "," << (h.criterion == SMF::Fairing_criterion::CURVATURE ? "H" : "U") << ","
         << h.H_avg << "," << h.U_avg << "," << h.average_move;
      if(i < hist_off.history.size())
        os << "," << hist_off.history[i].H_avg << "," << hist_off.history[i].U_avg << ","
           << hist_off.history[i].average_move;
      os << "\n";
    }
  }
  // qualitative shape at the centre: total angle defect of the disc r < 0.3
  const Flat_mesh conn = smf_quality::flatten(s.clean);
  std::vector<std::size_t> centre;
  for(std::size_t v = 0; v < conn.p.size(); ++v)
    if(conn.p[v].x() * conn.p[v].x() + conn.p[v].y() * conn.p[v].y() < 0.09) centre.push_back(v);
  md << "Centre of the saddle (the " << centre.size()
     << " vertices with x² + y² < 0.3² on the clean patch): total angle defect (integrated Gaussian "
        "curvature; negative = hyperbolic).\n\n| mesh | Σ angle defect (rad) |\n|---|---|\n";
  md << "| clean | " << fixed(smf_quality::total_angle_defect(conn, centre), 4) << " |\n";
  md << "| noisy | " << fixed(smf_quality::total_angle_defect(flat_like(conn, r.noisy), centre), 4) << " |\n";
  for(const auto& f : r.fair)
    md << "| fair_mesh " << f.first << " it | "
       << fixed(smf_quality::total_angle_defect(flat_like(conn, f.second.mesh), centre), 4) << " |\n";
  md << "| fair_mesh 150 it, use_safety_constraints(false) | "
     << fixed(smf_quality::total_angle_defect(flat_like(conn, r.unsafe), centre), 4) << " |\n";
  md << "\nH_avg, U_avg per iteration: saddle_history.csv, plot saddle_history.png.\n\n";
  save_for_render(r.fair.at(600).mesh, "saddle_4_fair600", s.view);
}

void vase(std::ostream& md)
{
  Set_spec s;
  s.name = "vase";
  s.title = "Vase (closed solid of revolution), σ = E_avg (Fig. 6)";
  s.clean = make_vase(5);
  s.sigma_rel = 1.;
  s.seed = 11;
  s.fair_counts = {100};
  s.primary = 100;
  s.view = "--up=+Z";
  s.note = "Icosphere (5 Loop levels) mapped onto a vase profile.";
  Set_result r = denoising_set(s, md);

  // stability: add σ = E/2 to the result and fair 50 more iterations
  const double E = smf_test::mean_edge_length(s.clean);
  const Mesh& A = r.fair.at(100).mesh;
  Mesh noisy2 = A;
  smf_test::add_noise(noisy2, 0.5 * E, 12);
  Fair_result B = fair(noisy2, 50);
  const Flat_mesh conn = smf_quality::flatten(s.clean);
  const Reference ref_clean(conn), ref_A(flat_like(conn, A));
  std::vector<Row> rows = {
      {"A = fair_mesh(clean + N(E), 100)", "", "100", r.fair.at(100).seconds, ref_clean.evaluate(flat_like(conn, A))},
      {"A + N(E/2) (seed 12)", "", "—", 0., ref_clean.evaluate(flat_like(conn, noisy2))},
      {"B = fair_mesh(A + N(E/2), 50)", "", "50", B.seconds, ref_clean.evaluate(flat_like(conn, B.mesh))},
  };
  std::vector<Row> rowsA{
      {"A + N(E/2) vs A", "", "—", 0., ref_A.evaluate(flat_like(conn, noisy2))},
      {"B vs A", "", "50", B.seconds, ref_A.evaluate(flat_like(conn, B.mesh))},
  };
  {
    Fair_setting off;
    off.safety = 0;
    const Fair_result A0 = fair(r.noisy, 100, off);
    Mesh noisy2b = A0.mesh;
    smf_test::add_noise(noisy2b, 0.5 * E, 12);
    const Fair_result B0 = fair(noisy2b, 50, off);
    const Reference ref_A0(flat_like(conn, A0.mesh));
    rows.push_back({"A' = same as A, use_safety_constraints(false)", "", "100", A0.seconds,
                    ref_clean.evaluate(flat_like(conn, A0.mesh))});
    rows.push_back({"B' = same as B, use_safety_constraints(false)", "", "50", B0.seconds,
                    ref_clean.evaluate(flat_like(conn, B0.mesh))});
    rowsA.push_back({"B' vs A' (use_safety_constraints(false))", "", "50", B0.seconds,
                     ref_A0.evaluate(flat_like(conn, B0.mesh))});
    save_for_render(B0.mesh, "vase_6_B_no_safety", s.view);
  }
  write_table("vase_stability", "Vase stability (Fig. 6): against the clean vase", "", rows, md);
  write_table("vase_stability_vs_A", "Vase stability (Fig. 6): B against A (distances / E_avg of A)",
              "How close the second fairing B comes back to the first result A.", rowsA, md);
  save_for_render(noisy2, "vase_4_A_plus_noise", s.view);
  save_for_render(B.mesh, "vase_5_B", s.view);
}

void bunny(std::ostream& md)
{
  Set_spec s;
  s.name = "bunny";
  s.title = "Bunny (CGAL bunny00), σ = E_avg / 5 (Fig. 7)";
  const std::string p = cgal_mesh("bunny00.off");
  if(p.empty() || !load(p, s.clean))
  {
    md << "### Bunny\n\nSkipped: CGAL's bunny00.off not found.\n\n";
    return;
  }
  s.sigma_rel = 0.2;
  s.seed = 21;
  s.fair_counts = {10, 20, 1000};
  s.primary = 20;
  const Set_result r = denoising_set(s, md);
  save_for_render(r.fair.at(10).mesh, "bunny_2_fair10");
  save_for_render(r.fair.at(1000).mesh, "bunny_4_fair1000");
}

void horse(std::ostream& md)
{
  Set_spec s;
  s.name = "horse";
  s.title = "Horse (Cyberware), σ = E_avg / 4 (Fig. 9)";
  const std::string p = data_mesh("horse_cyberware.off");
  if(p.empty() || !load(p, s.clean))
  {
    md << "### Horse\n\nSkipped: horse_cyberware.off not found in " << opt.data << ".\n\n";
    return;
  }
  s.sigma_rel = 0.25;
  s.seed = 31;
  s.fair_counts = {20, 50};
  s.primary = 20;
  s.view = "--up=+Z --camera-azimuth-angle=90";
  s.note = "The paper does not state the horse's iteration count; 20 (the package default) is checked.";
  denoising_set(s, md);
}

void open_scan(std::ostream& md)
{
  Set_spec s;
  s.name = "open_scan";
  std::string p = data_mesh("julius_scan.off"), label = "julius_scan (open bust)";
  if(p.empty()) { p = data_mesh("face_scan_euclid.off"); label = "face_scan_euclid (open face)"; }
  if(p.empty()) { p = cgal_mesh("nefertiti.off"); label = "CGAL nefertiti (open)"; }
  if(p.empty() || !load(p, s.clean))
  {
    md << "### Open scan\n\nSkipped: no open scan found.\n\n";
    return;
  }
  s.title = "Open scan " + label + ", σ = E_avg / 5, 20 iterations (Fig. 10 setting)";
  s.sigma_rel = 0.2;
  s.seed = 41;
  s.fair_counts = {20};
  s.primary = 20;
  if(label.rfind("julius", 0) == 0) s.view = "--camera-azimuth-angle=-60";
  s.note = "Scan with one boundary loop.";
  denoising_set(s, md);
}

// Fig. 1 / 10: a raw scan, no noise added; the reference is the input itself.
void raw_scan(const std::string& name, const std::string& file, const std::string& title,
              const std::vector<unsigned int>& counts, std::ostream& md, bool histograms, const std::string& view = "")
{
  const unsigned int k = counts.front();  // targets, renders and histograms
  Mesh in;
  const std::string p = data_mesh(file);
  if(p.empty() || !load(p, in))
  {
    md << "### " << title << "\n\nSkipped: " << file << " not found in " << opt.data << ".\n\n";
    return;
  }
  std::cout << "== " << name << ": " << num_vertices(in) << " vertices" << std::endl;
  const Flat_mesh conn = smf_quality::flatten(in);
  const Reference ref(conn);
  std::vector<Row> rows = {{"raw input (= reference)", "", "—", 0., ref.evaluate(conn)}};
  Fair_result fr = fair(in, k);
  rows.push_back({"fair_mesh", Fair_setting().label(), std::to_string(k), fr.seconds,
                  ref.evaluate(flat_like(conn, fr.mesh))});
  Fair_setting off;
  off.safety = 0;
  const Fair_result unsafe = fair(in, k, off);
  rows.push_back({"fair_mesh, use_safety_constraints(false)", off.label(), std::to_string(k), unsafe.seconds,
                  ref.evaluate(flat_like(conn, unsafe.mesh))});
  const Documented_option option = regularity_option();
  const Fair_result regular = fair(in, k, option.setting);
  rows.push_back({"fair_mesh, " + option.name, option.setting.label(), std::to_string(k), regular.seconds,
                  ref.evaluate(flat_like(conn, regular.mesh))});
  for(std::size_t i = 1; i < counts.size(); ++i)
  {
    const Fair_result more = fair(in, counts[i]);
    rows.push_back({"fair_mesh", Fair_setting().label(), std::to_string(counts[i]), more.seconds,
                    ref.evaluate(flat_like(conn, more.mesh))});
  }
  std::ostringstream note;
  note << num_vertices(in) << " vertices, " << num_faces(in) << " faces, " << fr.stats.number_of_boundary_loops
       << " boundary loops; no noise added, metrics against the raw input. "
       << "Moves without admissible root: " << fr.stats.number_of_no_admissible_root_moves
       << ", degenerate: " << fr.stats.number_of_degenerate_moves << ".";
  write_table(name, title, note.str(), rows, md);
  std::vector<Target> t = check_targets(title, rows[1], rows[0], {});
  for(const Target& x : check_targets(title, rows[2], rows[0], {}, "use_safety_constraints(false)")) t.push_back(x);
  for(const Target& x : check_targets(title, rows[3], rows[0], {}, option.name)) t.push_back(x);
  write_targets(name, t);
  save_for_render(in, name + "_0_input", view);
  save_for_render(fr.mesh, name + "_1_fair" + std::to_string(k), view);
  if(histograms)
  {
    // log-spaced histograms of edge lengths / E_avg and areas / (sqrt(3)/4 E_avg^2)
    const double E = conn.mean_edge_length(), A0 = std::sqrt(3.) / 4. * E * E;
    const Flat_mesh after = flat_like(conn, fr.mesh);
    auto hist = [](const std::vector<double>& x, double unit, std::vector<double>& h, double lo, double hi, int nb) {
      h.assign(nb, 0.);
      for(double v : x)
      {
        const double l = std::log10(std::max(v / unit, 1e-300));
        const int b = int(std::floor((l - lo) / (hi - lo) * nb));
        h[std::min(nb - 1, std::max(0, b))] += 1.;
      }
    };
    const int nb = 60;
    std::vector<double> e0, e1, a0, a1;
    hist(smf_quality::edge_lengths(conn), E, e0, -2., 1., nb);
    hist(smf_quality::edge_lengths(after), E, e1, -2., 1., nb);
    hist(smf_quality::face_areas(conn), A0, a0, -4., 1., nb);
    hist(smf_quality::face_areas(after), A0, a1, -4., 1., nb);
    std::ofstream os(opt.out + "/" + name + "_histograms.csv");
    os << "edge_rel,edges_before,edges_after,area_rel,areas_before,areas_after\n";
    for(int b = 0; b < nb; ++b)
      os << std::pow(10., -2. + 3. * (b + 0.5) / nb) << "," << e0[b] << "," << e1[b] << ","
         << std::pow(10., -4. + 5. * (b + 0.5) / nb) << "," << a0[b] << "," << a1[b] << "\n";
    md << "Histograms of edge lengths and triangle areas before/after: " << name << "_histograms.png.\n\n";
  }
}

void face_scan(std::ostream& md)
{
  raw_scan("face_scan", "face_scan_euclid.off", "Real open face scan face_scan_euclid, 20 iterations (Fig. 10)",
           {20, 100}, md, true);
}

void histograms(std::ostream& md)
{
  raw_scan("rangescan", "bunny_rangescan_bun000.off",
           "Raw range scan bunny_rangescan_bun000 (one range image), 20 iterations (Fig. 1)", {20, 100}, md, true);
  // the most irregular meshes of the data set (edge-length CV 0.40 and 0.74)
  raw_scan("nicolo_scan", "nicolo_scan.off", "Irregular open scan nicolo_scan, 20 iterations (Fig. 1)", {20, 100}, md,
           true);
  raw_scan("dragon50k", "dragon_stanford_50k.off", "Irregular decimated dragon_stanford_50k, 20 iterations (Fig. 1)",
           {20, 100}, md, true);
}

// What the faithful method's misses depend on: the schedule, λ, λu, the count,
// and (through the public curvature_traits parameter) what step 4 does with its root.
void diagnosis(std::ostream& md)
{
  md << "### Diagnosis: schedule, λ, λu, iterations, step-4 guards (public parameters only)\n\n"
        "Same noisy inputs (and seeds) as above; `clean` runs fair the clean mesh itself (drift of the method). "
        "{nH,nU}: curvature iterations then irregularity iterations per cycle. `default` rows use the package's "
        "defaults; every {nH,nU}, λ, λu and guard variant runs with use_safety_constraints(false), i.e. the "
        "paper's algorithm as printed (compare with the use_safety_constraints(false) rows). Guards are "
        "smf_quality::Guarded_curvature_traits passed as `curvature_traits` (diagnosis only, see its header).\n\n";
  struct Case
  {
    std::string name;
    Mesh clean;
    double sigma;
    unsigned int seed;
  };
  std::vector<Case> cases;
  cases.push_back({"vase", make_vase(5), 1., 11});
  {
    Mesh b;
    const std::string p = cgal_mesh("bunny00.off");
    if(!p.empty() && load(p, b)) cases.push_back({"bunny", b, 0.2, 21});
  }
  {
    Mesh h;
    const std::string p = data_mesh("horse_cyberware.off");
    if(!p.empty() && load(p, h)) cases.push_back({"horse", h, 0.25, 31});
  }
  {
    Mesh j;
    const std::string p = data_mesh("julius_scan.off");
    if(!p.empty() && load(p, j)) cases.push_back({"open_scan", j, 0.2, 41});
  }
  {
    Mesh r;
    const std::string p = data_mesh("bunny_rangescan_bun000.off");
    if(!p.empty() && load(p, r)) cases.push_back({"rangescan (raw)", r, 0., 0});
  }
  struct Variant
  {
    std::string label;
    Fair_setting s;
    std::vector<unsigned int> counts;
    bool on_clean;
  };
  auto sched = [](std::size_t h, std::size_t u, double l = paper_lambda, double lu = paper_lambda_u) {
    Fair_setting s;
    s.safety = 0;  // the paper as printed, so that the variants compare the method itself
    s.lambda = l;
    s.lambda_u = lu;
    s.has_schedule = true;
    s.schedule.curvature_iterations = h;
    s.schedule.irregularity_iterations = u;
    return s;
  };
  auto guard = [](smf_quality::Guard g, double f) {
    Fair_setting s;
    s.safety = 0;
    s.has_guard = true;
    s.guard = g;
    s.guard_fraction = f;
    return s;
  };
  auto safety = [](int on) {
    Fair_setting s;
    s.safety = on;
    return s;
  };
  auto emulated = []() {
    Fair_setting s;
    s.emulated_fold_guard = true;
    return s;
  };
  const std::vector<unsigned int> c20_100 = {20, 100};
  const std::vector<Variant> variants = {
      {"default", Fair_setting(), {10, 20, 50, 100, 200}, true},
      {"{1,1}", sched(1, 1), c20_100, false},
      {"curvature only {1,0}", sched(1, 0), c20_100, false},
      {"irregularity only {0,1}", sched(0, 1), c20_100, true},
      {"{2,1}", sched(2, 1), {21, 99}, false},
      {"{1,2}", sched(1, 2), {21, 99}, false},
      {"{10,10}", sched(10, 10), c20_100, false},
      {"{1,1} λ=0.3", sched(1, 1, 0.3), {20, 50, 100}, false},
      {"{1,1} λ=0.03", sched(1, 1, 0.03), c20_100, false},
      {"{1,1} λu=0.1", sched(1, 1, 0.1, 0.1), c20_100, true},
      {"{1,1} λu=0.5", sched(1, 1, 0.1, 0.5), c20_100, false},
      {"guard: unguarded wrapper", guard(smf_quality::Guard::NONE, 0.), {20}, false},
      {"guard: no-fold clamp 0.5", guard(smf_quality::Guard::NO_FOLD, 0.5), {20}, false},
      {"guard: step cap 0.25", guard(smf_quality::Guard::CAP, 0.25), {20}, false},
      {"guard: step cap 0.1", guard(smf_quality::Guard::CAP, 0.1), {20}, false},
      {"guard: normal component only", guard(smf_quality::Guard::NORMAL, 0.), {20}, false},
      {"use_safety_constraints(false)", safety(0), c20_100, true},
      {"use_safety_constraints(true)", safety(1), c20_100, true},
      {"emulated fold guard (undo fold-creating moves only)", emulated(), c20_100, true},
  };
  std::ofstream csv(opt.out + "/diagnosis.csv");
  csv << csv_header;
  md << "| set | input | variant | iterations | mean d/E | normal err ° | vol/area ratio | edge CV | <20° % | "
        "flipped (at boundary) | new folds | shape agr | no-root moves | shortened / undone moves |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto line = [&](const std::string& set, const std::string& input, const std::string& variant,
                  const std::string& k, const Metrics& m, const std::string& noroot,
                  const std::string& undone = "—") {
    md << "| " << set << " | " << input << " | " << variant << " | " << k << " | " << fixed(m.mean_distance, 4)
       << " | " << fixed(m.normal_error_deg, 2) << " | " << fixed(m.closed ? m.volume_ratio : m.area_ratio, 5)
       << " | " << fixed(m.edge_cv, 3) << " | " << fixed(100. * m.thin_share, 1) << " | " << m.flipped_faces << " ("
       << m.flipped_boundary_faces << ") | " << m.new_folds << " | " << fixed(m.shape_agreement, 3) << " | " << noroot
       << " | " << undone << " |\n";
  };
  for(const Case& c : cases)
  {
    const double E = smf_test::mean_edge_length(c.clean);
    Mesh noisy = c.clean;
    if(c.sigma > 0.) smf_test::add_noise(noisy, c.sigma * E, c.seed);
    const std::string input = c.sigma > 0. ? "noisy σ=" + fmt(c.sigma) + "E" : "raw";
    const Flat_mesh conn = smf_quality::flatten(c.clean);
    const Reference ref(conn);
    if(c.sigma > 0.) line(c.name, input, "(input itself)", "—", ref.evaluate(flat_like(conn, noisy)), "—");
    for(const Variant& v : variants)
    {
      const bool raw_variant = v.label.rfind("guard", 0) == 0 || v.label.rfind("use_safety", 0) == 0 ||
                               v.label.rfind("emulated", 0) == 0 || v.label == "default" ||
                               v.label.rfind("irregularity only", 0) == 0 || v.label == "{1,1} λu=0.1";
      if(c.sigma == 0. && !raw_variant) continue;
      for(int pass = 0; pass < 2; ++pass)
      {
        if(pass == 1 && (!v.on_clean || c.sigma == 0.)) continue;
        const Mesh& in = pass == 0 ? noisy : c.clean;
        for(unsigned int k : v.counts)
        {
          if(pass == 1 && k != 20 && k != 100) continue;
          Fair_result fr = fair(in, k, v.s);
          const Metrics m = ref.evaluate(flat_like(conn, fr.mesh));
          line(c.name, pass == 0 ? input : "clean", v.label, std::to_string(k), m,
               std::to_string(fr.stats.number_of_no_admissible_root_moves), undone_moves(fr));
          csv << csv_row(c.name + (pass == 0 ? "" : " (clean)"), Row{v.label, v.s.label(), std::to_string(k), fr.seconds, m});
        }
      }
    }
    std::cout << "  diagnosis " << c.name << " done" << std::endl;
  }
  md << "\n";
}

// ---------------------------------------------------------------- merge

const std::vector<std::string> order = {"saddle", "vase", "bunny", "horse", "open_scan", "face_scan", "histograms",
                                        "diagnosis"};

std::string slurp(const std::string& f)
{
  std::ifstream is(f);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

void merge()
{
  std::ofstream sum(opt.out + "/summary.md");
  sum << "# Surface_mesh_fairing quality benchmark\n\n"
         "Generated by run_quality_experiments.sh (quality_experiments). d/E: distance relative to the reference "
         "mean edge length; normal err: mean face-normal angle to the reference; Hausdorff: symmetric, sampled at "
         "vertices (AABB both ways); K/H agr: share of the reference's salient vertices (|curvature| in the top 20 % "
         "and ≥ 0.1 × its 99th percentile, 2-ring discs away from the boundary) whose sign of Gaussian (angle "
         "defect) / mean (Steiner edge formula) curvature is kept; shape agr: both pooled. <20° %: share of "
         "triangles whose minimum angle is below 20°.\n\n";
  for(const std::string& n : order)
  {
    const std::string f = opt.out + "/" + n + ".md";
    if(file_exists(f)) sum << slurp(f) << "\n";
  }
  std::ofstream tg(opt.out + "/targets.md");
  tg << "# Targets at the paper's parameters (λ = 0.1, λu = 0.01), and at the documented options\n\n"
        "`package defaults`: everything else at the package's defaults (whatever the core sets, e.g. its flip "
        "safety); `use_safety_constraints(false)`: the same without the core's flip safety, i.e. the paper's "
        "algorithm as printed; `option ...`: the parameter options of the manual (Choosing parameters), the "
        "one for noise on the noisy sets, the one for regularity on the raw scans, other parameters at the "
        "package defaults.\n\n| set | configuration | target | value | threshold | result |\n"
        "|---|---|---|---|---|---|\n";
  std::size_t met = 0, missed = 0;
  std::map<std::string, std::pair<std::size_t, std::size_t> > by_config;
  for(const std::string& n :
      {"saddle", "vase", "bunny", "horse", "open_scan", "face_scan", "rangescan", "nicolo_scan", "dragon50k"})
  {
    std::ifstream is(opt.out + "/" + n + ".targets.csv");
    std::string line;
    while(std::getline(is, line))
    {
      std::stringstream ls(line);
      std::string cell;
      tg << "|";
      bool last_met = false;
      std::string config;
      for(int c = 0; std::getline(ls, cell, '\t'); ++c)
      {
        tg << " " << cell << " |";
        last_met = cell == "met";
        if(c == 1) config = cell;
      }
      tg << "\n";
      (last_met ? met : missed)++;
      (last_met ? by_config[config].first : by_config[config].second)++;
    }
  }
  tg << "\n" << met << " met, " << missed << " missed";
  for(const auto& c : by_config) tg << "; " << c.first << ": " << c.second.first << " met, " << c.second.second << " missed";
  tg << ".\n";
}

} // namespace

int main(int argc, char* argv[])
{
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "--out") opt.out = next();
    else if(a == "--meshes") opt.meshes = next();
    else if(a == "--data") opt.data = next();
    else if(a == "--only")
    {
      std::stringstream ss(next());
      std::string n;
      while(std::getline(ss, n, ',')) opt.only.insert(n);
    }
    else
    {
      std::cerr << "usage: quality_experiments --out DIR [--meshes DIR] [--data DIR] [--only a,b,...]\n";
      return EXIT_FAILURE;
    }
  }
  typedef void (*Experiment)(std::ostream&);
  const std::map<std::string, Experiment> experiments = {
      {"saddle", saddle},       {"vase", vase},           {"bunny", bunny},           {"horse", horse},
      {"open_scan", open_scan}, {"face_scan", face_scan}, {"histograms", histograms}, {"diagnosis", diagnosis}};
  int failures = 0;
  for(const std::string& n : order)
  {
    if(!opt.selected(n)) continue;
    const Clock::time_point t0 = Clock::now();
    std::ostringstream md;
    try
    {
      experiments.at(n)(md);
    }
    catch(const std::exception& e)
    {
      ++failures;
      md << "### " << n << "\n\nFailed: " << e.what() << "\n\n";
      std::cerr << n << " failed: " << e.what() << std::endl;
    }
    std::ofstream(opt.out + "/" + n + ".md") << md.str();
    std::cout << "-- " << n << " done in " << since(t0) << " s" << std::endl;
  }
  {
    std::ofstream os(opt.meshes + "/renders.txt", std::ios::app);
    for(const std::string& r : render_list) os << r << "\n";
  }
  merge();
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
