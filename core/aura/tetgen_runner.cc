#include "core/aura/tetgen_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace aura {
namespace {

namespace fs = std::filesystem;

bool IsExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// Next non-comment, non-empty line of a TetGen file.
bool NextLine(std::istream& in, std::istringstream* line) {
  std::string s;
  while (std::getline(in, s)) {
    const auto hash = s.find('#');
    if (hash != std::string::npos) s.resize(hash);
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    line->clear();
    line->str(s);
    return true;
  }
  return false;
}

std::string Tail(const fs::path& log, size_t max_chars = 1500) {
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

absl::Status Failed(const std::string& what) { return absl::InternalError("RunTetgen: " + what); }

// RAII temporary directory: removed on every exit path once Create succeeded.
struct TempDir {
  fs::path path;
  TempDir() = default;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
  absl::Status Create() {
    std::error_code ec;
    const fs::path tmp = fs::temp_directory_path(ec);
    std::string tmpl = (tmp / "aura_tetgen_XXXXXX").string();
    if (ec || ::mkdtemp(tmpl.data()) == nullptr)
      return Failed("cannot create a temporary directory in " + tmp.string());
    path = tmpl;
    return absl::OkStatus();
  }
};

absl::Status WriteSmesh(const TetgenInput& in, const fs::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) return Failed("cannot write " + file.string());
  // Part 1: nodes, numbered from 0 so TetGen's output uses our indices; the interior points
  // follow as isolated nodes of the PLC, which TetGen keeps as vertices in this order. (Its
  // -i path, which inserts them after the boundary recovery and hole removal, crashes
  // (SIGSEGV) on some inputs with holes: on one body skin for ANY point inside the shell.)
  const int np = static_cast<int>(in.points.rows());
  std::fprintf(f, "%d 3 0 0\n", np + static_cast<int>(in.interior_points.rows()));
  for (int i = 0; i < np; ++i)
    std::fprintf(f, "%d %.17g %.17g %.17g\n", i, in.points(i, 0), in.points(i, 1),
                 in.points(i, 2));
  for (int i = 0; i < in.interior_points.rows(); ++i)
    std::fprintf(f, "%d %.17g %.17g %.17g\n", np + i, in.interior_points(i, 0),
                 in.interior_points(i, 1), in.interior_points(i, 2));
  // Part 2: facets with boundary markers.
  std::fprintf(f, "%d 1\n", static_cast<int>(in.facets.rows()));
  for (int i = 0; i < in.facets.rows(); ++i)
    std::fprintf(f, "3 %d %d %d %d\n", in.facets(i, 0), in.facets(i, 1), in.facets(i, 2),
                 in.facet_markers[i]);
  // Part 3: holes. Part 4: no regions.
  std::fprintf(f, "%d\n", static_cast<int>(in.holes.rows()));
  for (int i = 0; i < in.holes.rows(); ++i)
    std::fprintf(f, "%d %.17g %.17g %.17g\n", i, in.holes(i, 0), in.holes(i, 1), in.holes(i, 2));
  std::fprintf(f, "0\n");
  std::fclose(f);
  return absl::OkStatus();
}

}  // namespace

std::string FindTetgen(const std::string& program) {
  const std::string name = program.empty() ? "tetgen" : program;
  if (name.find('/') != std::string::npos) return IsExecutable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / name;
    if (IsExecutable(candidate)) return candidate.string();
  }
  return "";
}

std::string TetgenSwitches(double radius_edge_ratio, double min_dihedral_deg) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "-pq%.3g/%.3gYQ", radius_edge_ratio, min_dihedral_deg);
  return buf;
}

absl::StatusOr<TetgenOutput> RunTetgen(const TetgenInput& in, const std::string& switches,
                                       const std::string& program) {
  const std::string exe = FindTetgen(program);
  if (exe.empty())
    return absl::NotFoundError("RunTetgen: the tetgen program (" +
                               (program.empty() ? std::string("tetgen") : program) +
                               ") is not on PATH; install Debian's 'tetgen' package or set "
                               "AuraOptions::tetgen_program");
  if (static_cast<int>(in.facet_markers.size()) != in.facets.rows())
    return absl::InvalidArgumentError("RunTetgen: one marker per facet required");
  TempDir dir;
  if (absl::Status s = dir.Create(); !s.ok()) return s;
  const fs::path smesh = dir.path / "in.smesh", log = dir.path / "tetgen.log";
  if (absl::Status s = WriteSmesh(in, smesh); !s.ok()) return s;
  const std::string run_switches = switches;

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string arg0 = exe, arg1 = run_switches, arg2 = smesh.string();
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), nullptr};
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawn_rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_rc != 0) return Failed("cannot start " + exe);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  TetgenOutput out;
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Failed(exe + " " + switches + " failed (status " + std::to_string(status) + "):\n" +
                  Tail(log));

  std::ifstream node(dir.path / "in.1.node"), ele(dir.path / "in.1.ele"),
      face(dir.path / "in.1.face");
  if (!node || !ele) return Failed("no mesh written:\n" + Tail(log));
  std::istringstream line;
  int n = 0, dim = 0, nattr = 0, nbm = 0;
  if (!NextLine(node, &line) || !(line >> n >> dim >> nattr >> nbm) || dim != 3)
    return Failed("bad .node header");
  if (n < in.points.rows())
    return Failed("TetGen dropped input points (" + std::to_string(n) + " < " +
                  std::to_string(in.points.rows()) + ")");
  out.V.resize(n, 3);
  int first = -1;
  for (int i = 0; i < n; ++i) {
    int id = 0;
    if (!NextLine(node, &line) || !(line >> id >> out.V(i, 0) >> out.V(i, 1) >> out.V(i, 2)))
      return Failed("truncated .node file");
    if (first < 0) first = id;
    if (id - first != i) return Failed(".node not numbered in order");
  }
  // Input and interior points must come back first, in order and unmoved; then copy our
  // exact values over the printed ones so the skin rows are bit-identical.
  Vertices given(in.points.rows() + in.interior_points.rows(), 3);
  given << in.points, in.interior_points;
  if (n < given.rows())
    return Failed("TetGen dropped interior points (" + std::to_string(n) + " < " +
                  std::to_string(given.rows()) + ")");
  const double moved = (out.V.topRows(given.rows()) - given).cwiseAbs().maxCoeff();
  if (given.rows() > 0 && moved > 1e-9)
    return Failed("TetGen moved input points (by " + std::to_string(moved) + " m)");
  out.V.topRows(given.rows()) = given;

  int nt = 0, corners = 0, tattr = 0;
  if (!NextLine(ele, &line) || !(line >> nt >> corners >> tattr) || corners != 4)
    return Failed("bad .ele header (need linear tets)");
  out.T.resize(nt, 4);
  for (int t = 0; t < nt; ++t) {
    int id = 0;
    if (!NextLine(ele, &line) || !(line >> id >> out.T(t, 0) >> out.T(t, 1) >> out.T(t, 2) >>
                                   out.T(t, 3)))
      return Failed("truncated .ele file");
  }
  out.T.array() -= first;
  if (face) {
    int nf = 0, has_marker = 0;
    if (NextLine(face, &line) && (line >> nf >> has_marker)) {
      out.boundary_faces.resize(nf, 3);
      out.boundary_markers.assign(nf, 0);
      for (int f = 0; f < nf; ++f) {
        int id = 0;
        if (!NextLine(face, &line) || !(line >> id >> out.boundary_faces(f, 0) >>
                                        out.boundary_faces(f, 1) >> out.boundary_faces(f, 2)))
          return Failed("truncated .face file");
        if (has_marker) line >> out.boundary_markers[f];
      }
      out.boundary_faces.array() -= first;
    }
  }
  return out;
}

}  // namespace aura
