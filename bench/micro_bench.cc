// aura-micro-bench: Google Benchmark micro-benchmarks of the per-frame kernels, one stage each,
// on the built-in cast (from --assets DIR; default the test suite's build/test-cast) or on the
// IK tests' small character. aura-bench times whole frames and the offline build; these say
// where a frame's time goes and what one change to a kernel is worth.
//
//   build/bin/aura-micro-bench [--assets DIR] [--benchmark_filter=REGEX] [--benchmark_format=json]
//
// Per area:
//   Skinning/*      linear blend skinning (paper eq. 1) of a cast member's skin; the whole
//                   aura posed (FK, LBS, tree refit) as the measurement path does it
//   Locate/*        point location in the aura: the tet trees of every part from scratch, and
//                   the walk from a neighbouring tet (temporal coherence, narrow_phase.h)
//   Ik/*            one warm-started frame's solve over ~500 / 100 interaction constraints,
//                   with every joint or the fingers frozen (the session's default), and one
//                   LM iteration's parts: linearisation (J, J^T J) and the Cholesky factorisation
//   Body/MakeBody   one body of the built-in parametric model (aura-build's first stage)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/character/asset_directory.h"
#include "core/collision/narrow_phase.h"
#include "core/collision/posed_character.h"
#include "core/ik/pose_blend.h"
#include "core/ik/two_character_ik.h"
#include "core/retarget/runtime_character.h"
#include "core/skinning/linear_blend.h"
#include "tests/ik/test_character.h"

namespace aura {
namespace {

std::string g_assets = AURA_DEFAULT_CAST_DIR;

// One cast member with its collision model, loaded once; null (and the benchmark skipped with
// a message) when the asset directory cannot be read.
const RuntimeCharacter* CastMember(const std::string& name, benchmark::State& state) {
  static const absl::StatusOr<AssetDirectory> cast = LoadAssetDirectory(g_assets);
  static std::map<std::string, RuntimeCharacter> loaded;
  if (!cast.ok()) {
    state.SkipWithError(
        ("no cast in " + g_assets +
         " (aura-build cast --out DIR, then --assets DIR): " + std::string(cast.status().message()))
            .c_str());
    return nullptr;
  }
  auto it = loaded.find(name);
  if (it == loaded.end()) {
    absl::StatusOr<CharacterModelPtr> m = cast->Find(name);
    if (!m.ok()) {
      state.SkipWithError(std::string(m.status().message()).c_str());
      return nullptr;
    }
    it = loaded.emplace(name, MakeRuntimeCharacter(*m)).first;
  }
  return &it->second;
}

// A pose away from rest: both arms raised forward, a turned torso.
Pose ReachingPose(const Skeleton& skeleton) {
  Pose p = Pose::Rest(skeleton);
  p.local_rotations[kSpine2] = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  p.local_rotations[kLeftShoulder] = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY());
  p.local_rotations[kRightShoulder] = Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitY());
  p.local_rotations[kLeftElbow] = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY());
  return p;
}

void BM_SkinVertices(benchmark::State& state) {
  const RuntimeCharacter* c = CastMember("average_man", state);
  if (!c) return;
  const Body& body = c->model->body;
  JointTransforms joints;
  ForwardKinematics(body.skeleton, ReachingPose(body.skeleton), &joints);
  SkinningTransforms transforms;
  ComputeSkinningTransforms(body.skeleton, joints, &transforms);
  Vertices out;
  for (auto _ : state) {
    SkinVertices(body.weights, transforms, body.skin.V, &out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * body.skin.V.rows());
  state.counters["vertices"] = static_cast<double>(body.skin.V.rows());
}
BENCHMARK(BM_SkinVertices)
    ->Name("Skinning/SkinVertices/average_man")
    ->Unit(benchmark::kMicrosecond);

void BM_PoseCharacter(benchmark::State& state) {
  const RuntimeCharacter* c = CastMember("average_man", state);
  if (!c) return;
  PosedCharacter posed(c->collision);
  const Pose pose = ReachingPose(c->model->body.skeleton);
  for (auto _ : state) {
    PoseCharacter(*c->model, pose, &posed);
    benchmark::DoNotOptimize(posed.aura_world.data());
  }
  state.SetItemsProcessed(state.iterations() * c->model->aura.NumVertices());
  state.counters["aura_vertices"] = static_cast<double>(c->model->aura.NumVertices());
}
BENCHMARK(BM_PoseCharacter)
    ->Name("Skinning/PoseCharacter/average_man")
    ->Unit(benchmark::kMicrosecond);

// Every 7th tet's centroid of the posed aura: points that lie in the aura, spread over it.
struct LocateCase {
  PosedCharacter posed;
  std::vector<int> tets;
  std::vector<Eigen::Vector3d> points;
  explicit LocateCase(const RuntimeCharacter& c) : posed(c.collision) {
    PoseCharacter(*c.model, ReachingPose(c.model->body.skeleton), &posed);
    const Tetrahedra& T = c.model->aura.T;
    for (Eigen::Index t = 0; t < T.rows(); t += 7) {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < 4; ++k) centroid += posed.aura_world.row(T(t, k)).transpose() / 4;
      tets.push_back(static_cast<int>(t));
      points.push_back(centroid);
    }
  }
};

void BM_LocateInParts(benchmark::State& state) {
  const RuntimeCharacter* c = CastMember("average_man", state);
  if (!c) return;
  const LocateCase q(*c);
  int found = 0;
  for (auto _ : state) {
    found = 0;
    for (const Eigen::Vector3d& p : q.points) {
      found += LocateInParts(c->model->aura, q.posed, kAllParts, p).found();
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(q.points.size()));
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(q.points.size());
}
BENCHMARK(BM_LocateInParts)->Name("Locate/TetTrees/average_man")->Unit(benchmark::kMicrosecond);

void BM_WalkToPoint(benchmark::State& state) {
  const RuntimeCharacter* c = CastMember("average_man", state);
  if (!c) return;
  const LocateCase q(*c);
  const TetNeighbors& neighbors = c->collision->tet_neighbors;
  // Start each walk from a face neighbour of the tet that holds the point (a vertex that
  // moved into the next tet since the last frame).
  std::vector<int> starts;
  for (int t : q.tets) {
    int start = t;
    for (int k = 0; k < 4 && start == t; ++k) {
      if (neighbors(t, k) >= 0) start = neighbors(t, k);
    }
    starts.push_back(start);
  }
  int found = 0;
  for (auto _ : state) {
    found = 0;
    for (size_t i = 0; i < q.points.size(); ++i) {
      found += WalkToPoint(c->model->aura, q.posed, starts[i], q.points[i]).found();
    }
    benchmark::DoNotOptimize(found);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(q.points.size()));
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(q.points.size());
}
BENCHMARK(BM_WalkToPoint)
    ->Name("Locate/WalkFromNeighbour/average_man")
    ->Unit(benchmark::kMicrosecond);

// The IK tests' two small characters (tests/ik/test_character.h) and a source motion that
// interpolates between two random poses each: frame f's targets, and random constraints.
struct IkCase {
  ik::testing::TestCharacter a = ik::testing::MakeTestCharacter(1.0);
  ik::testing::TestCharacter b = ik::testing::MakeTestCharacter(0.85);
  std::vector<ik::InteractionConstraint> constraints;
  Pose a0, a1, b0, b1;
  ik::IkOptions options;

  IkCase(int num_constraints, bool freeze_fingers) {
    std::mt19937 rng(9);
    constraints = ik::testing::RandomConstraints(a, b, num_constraints, &rng);
    if (freeze_fingers) {
      for (auto& joints : options.optimize_joint) {
        for (int j = kLeftIndex1; j < kNumJoints; ++j) joints[j] = false;
      }
    }
    a0 = ik::testing::RandomPose(&rng, {0, 0.95, 0}, 0.4);
    a1 = ik::testing::RandomPose(&rng, {0, 0.95, 0}, 0.4);
    b0 = ik::testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.4);
    b1 = ik::testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.4);
  }
  std::array<ik::CharacterTargets, 2> Targets(double t) const {
    Pose sa, sb;
    ik::BlendPoses(a0, a1, t, &sa);
    ik::BlendPoses(b0, b1, t, &sb);
    return {ik::testing::TargetsFromPose(a.skeleton, sa, {}),
            ik::testing::TargetsFromPose(b.skeleton, sb, {})};
  }
};

// One warm-started frame: the solve from the previous frame's solution (30 frames of the
// motion, cycled; the solution carried on as a session carries it).
void BM_IkFrame(benchmark::State& state) {
  const IkCase c(static_cast<int>(state.range(0)), state.range(1) != 0);
  ik::TwoCharacterIk ik(c.a.View(), c.b.View(), c.options);
  constexpr int kFrames = 30;
  std::vector<std::array<ik::CharacterTargets, 2>> targets;
  for (int f = 0; f < kFrames; ++f) targets.push_back(c.Targets(f / (kFrames - 1.0)));
  std::array<Pose, 2> poses = {c.a0, c.b0};
  ik.Solve(c.constraints, targets[0], &poses);  // the cold start
  int f = 1, iterations = 0;
  for (auto _ : state) {
    const ik::IkSummary s = ik.Solve(c.constraints, targets[f], &poses);
    iterations += s.iterations;
    f = f + 1 < kFrames ? f + 1 : 1;
  }
  state.counters["unknowns"] = ik.num_parameters();
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IkFrame)
    ->Name("Ik/Frame")
    ->ArgNames({"constraints", "fingers_frozen"})
    ->Args({500, 0})
    ->Args({500, 1})
    ->Args({100, 1})
    ->Unit(benchmark::kMillisecond);

// One LM iteration's linearisation: residuals, Jacobian and the normal equations J^T J, J^T r.
void BM_IkLinearise(benchmark::State& state) {
  const IkCase c(500, state.range(0) != 0);
  ik::TwoCharacterIk ik(c.a.View(), c.b.View(), c.options);
  const std::array<ik::CharacterTargets, 2> targets = c.Targets(1.0);
  const std::array<Pose, 2> poses = {c.a0, c.b0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.Evaluate(c.constraints, targets, poses, nullptr, true));
  }
  state.counters["unknowns"] = ik.num_parameters();
}
BENCHMARK(BM_IkLinearise)
    ->Name("Ik/Linearise")
    ->ArgName("fingers_frozen")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

// The same iteration's Cholesky factorisation of the damped J^T J.
void BM_IkCholesky(benchmark::State& state) {
  const IkCase c(500, state.range(0) != 0);
  ik::TwoCharacterIk ik(c.a.View(), c.b.View(), c.options);
  ik.Evaluate(c.constraints, c.Targets(1.0), {c.a0, c.b0}, nullptr, true);
  Eigen::MatrixXd H = ik.normal_equations().H;
  H.diagonal().array() += 1e-3;
  Eigen::LLT<Eigen::MatrixXd> llt(H.rows());
  for (auto _ : state) {
    llt.compute(H);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
  }
  state.counters["unknowns"] = static_cast<double>(H.rows());
}
BENCHMARK(BM_IkCholesky)
    ->Name("Ik/Cholesky")
    ->ArgName("fingers_frozen")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

// One body of the built-in model (the template is built once, outside the timing: seconds).
void BM_MakeBody(benchmark::State& state) {
  static const BodyModel model = BodyModel::Build();
  const BodyShape& shape = BuiltInCast()[2];
  for (auto _ : state) {
    const Body body = model.MakeBody(shape);
    benchmark::DoNotOptimize(body.skin.V.data());
  }
  state.SetLabel(shape.name);
}
BENCHMARK(BM_MakeBody)->Name("Body/MakeBody")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace aura

int main(int argc, char** argv) {
  // Our own flag first (Google Benchmark rejects flags it does not know).
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--assets=", 9) == 0) {
      aura::g_assets = argv[i] + 9;
    } else if (std::strcmp(argv[i], "--assets") == 0 && i + 1 < argc) {
      aura::g_assets = argv[++i];
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
