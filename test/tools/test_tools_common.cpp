// The tools' shared code: every mode's report has every key and the distances of the mesh written,
// the output transaction leaves nothing after a failing write, and every option word parses back
// to its value.
#include "output_transaction.h"
#include "reconstruct_settings.h"
#include "report.h"
#include "json.h"

#include <olsa/annealing/options.h>
#include <olsa/annealing/parallel.h>
#include <olsa/evaluation/mesh_evaluation.h>
#include <olsa/io/cloud_io.h>
#include <olsa/io/mesh_io.h>
#include <olsa/surface/scan_pipeline.h>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

using olsa::surface::Split;

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string scratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "olsa_tools_common";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/" + name;
  std::remove(path.c_str());
  return path;
}

std::vector<Eigen::Vector3d> terrain() {
  std::vector<Eigen::Vector3d> points;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const double x = i + 0.25 * std::sin(j), y = j + 0.25 * std::cos(i);
      points.push_back({x, y, 0.2 * std::sin(0.3 * x) * std::cos(0.2 * y)});
    }
  return points;
}

std::vector<Eigen::Vector3d> sphere() {
  std::vector<Eigen::Vector3d> points;
  std::string error;
  EXPECT_TRUE(olsa::io::loadPoints(std::string(OLSA_TEST_DATA_DIR) + "/sphere_3000.xyz", points, nullptr, &error)) << error;
  return points;
}

/// The settings of an olsa_reconstruct run in `split` mode (the -cuts word, "" for one field).
olsa::tools::ReconstructSettings settings(Split split, const std::string& cuts) {
  olsa::tools::ReconstructSettings s;
  s.input = "in.xyz";
  s.output = "out.ply";
  s.cuts = cuts;
  s.options.split = split;
  s.options.annealing.iterations = 3000;
  s.options.annealing.vertices = split == Split::None ? 60 : 400;
  s.options.threads = 2;
  if (split == Split::Given) s.options.cuts = {olsa::segmentation::HalfSpace{Eigen::Vector3d::UnitZ(), 0.0}};
  return s;
}

void expectEveryKey(const std::string& report, const std::string& mode) {
  for (const std::string& key : olsa::tools::reportKeys())
    EXPECT_NE(report.find("\n  \"" + key + "\": "), std::string::npos) << mode << ": no key " << key;
}

TEST(Report, EveryModeWritesEveryKey) {
  struct Mode {
    std::string name;
    Split split;
    std::string cuts;
    std::vector<std::int32_t> levels;
    bool bounded = false;
  };
  const std::vector<Mode> modes = {{"one field", Split::None, "", {}, false},
                                   {"levels", Split::None, "", {30, 60}, false},
                                   {"max_error", Split::None, "", {}, true},
                                   {"given cuts", Split::Given, "cuts.txt", {}, false},
                                   {"halfspaces", Split::HalfSpaces, "halfspaces", {}, false},
                                   {"patches", Split::Patches, "patches", {}, false},
                                   {"auto", Split::Auto, "auto", {300, 400}, false}};
  for (const Mode& m : modes) {
    SCOPED_TRACE(m.name);
    olsa::tools::ReconstructSettings s = settings(m.split, m.cuts);
    s.options.levels = m.levels;
    if (m.bounded) s.options.max_error = 0.05;
    const auto result = olsa::surface::reconstruct(m.split == Split::None ? terrain() : sphere(), s.options);
    olsa::tools::ReportRun run;
    run.output = "out.ply";
    const std::string report = olsa::tools::buildReport(s, result, run);
    expectEveryKey(report, m.name);
    EXPECT_NE(report.find("\n  \"triangles\": " + std::to_string(result.finest().triangles.size()) + ",\n"), std::string::npos);
    EXPECT_NE(report.find("\n  \"split\": \"" + olsa::tools::reportSplitName(result.split) + "\""), std::string::npos);
    EXPECT_EQ(report.back(), '\n');
  }
}

// The distance keys hold the evaluation of the mesh as written, in units and in % of the diagonal;
// without one (-no_evaluate) they are null.
TEST(Report, DistancesAreTheEvaluationOfTheMeshWritten) {
  const olsa::tools::ReconstructSettings s = settings(Split::None, "");
  const std::vector<Eigen::Vector3d> points = terrain();
  const auto result = olsa::surface::reconstruct(points, s.options);
  const auto& m = result.finest();
  const olsa::evaluation::Evaluation ev = olsa::evaluation::evaluateMesh(points, olsa::io::makeMesh(m.vertices, m.triangles));
  olsa::tools::ReportRun run;
  run.output = "out.ply";
  run.evaluation = &ev;
  const std::string report = olsa::tools::buildReport(s, result, run);
  expectEveryKey(report, "evaluated");
  using olsa::tools::JsonObject;
  const auto has = [&](const std::string& key, double value, const char* indent) {
    EXPECT_NE(report.find(std::string("\n") + indent + "\"" + key + "\": " + JsonObject::number(value)), std::string::npos)
        << key << " " << value;
  };
  EXPECT_NE(report.find("\n  \"evaluated\": true,"), std::string::npos);
  has("diagonal", ev.diagonal, "  ");
  has("rms_cloud_to_mesh", ev.cloud_to_mesh.rms, "  ");
  has("rms_mesh_to_cloud", ev.mesh_to_cloud.rms, "  ");
  has("max_mesh_to_cloud", ev.mesh_to_cloud.max, "  ");
  has("two_sided_rms", ev.two_sided_rms, "  ");
  has("median_spacing", ev.median_spacing, "  ");
  has("mesh_to_cloud_rms_in_spacings", ev.mesh_to_cloud.rms / ev.median_spacing, "  ");
  has("rms_mesh_to_cloud", 100.0 * ev.mesh_to_cloud.rms / ev.diagonal, "    ");
  has("two_sided_rms", 100.0 * ev.two_sided_rms / ev.diagonal, "    ");
  EXPECT_GT(ev.median_spacing, 0.5);
  EXPECT_GT(ev.mesh_to_cloud.rms, 0.0);

  run.evaluation = nullptr;
  const std::string bare = olsa::tools::buildReport(s, result, run);
  expectEveryKey(bare, "not evaluated");
  EXPECT_NE(bare.find("\n  \"evaluated\": false,"), std::string::npos);
  EXPECT_NE(bare.find("\n  \"rms_mesh_to_cloud\": null,"), std::string::npos);
  EXPECT_NE(bare.find("\n    \"two_sided_rms\": null,"), std::string::npos);
}

// Both schemas the tool wrote before the one report builder: every key is still there.
TEST(Report, KeepsEveryKeyOfTheEarlierSchemas) {
  const std::vector<std::string> one_field = {
      "input", "output", "input_points", "skipped_points", "points", "vertices", "triangles", "initial_error",
      "final_error", "initial_rms", "final_rms", "final_max", "iterations", "requested_iterations",
      "iterations_automatic", "accepted", "seconds", "init_seconds", "anneal_seconds", "iterations_per_second",
      "initial_temperature", "seed", "init", "heights", "height_prior", "forced", "max_error", "max_error_norm",
      "move_vertex", "local_factor", "cooling", "steps_per_temperature", "start_temperature_factor", "refit_every",
      "plane_source", "plane", "plane_origin", "float64", "load_ms", "project_ms", "optimize_ms", "save_ms",
      "level_errors", "hierarchy_vertices", "hierarchy_final_errors"};
  const std::vector<std::string> cuts = {
      "input", "output", "input_points", "skipped_points", "points", "vertices", "triangles", "initial_error",
      "final_error", "initial_rms", "final_rms", "final_max", "iterations", "accepted", "seconds",
      "iterations_per_second", "seed", "init", "heights", "height_prior", "requested_iterations", "cuts_source",
      "split", "split_trials", "max_error", "max_error_norm", "budget", "forced", "float64", "cutting_seconds",
      "optimizing_seconds", "stitching_seconds", "strip_triangles", "gap_triangles", "skipped_fill_triangles", "flattened_tents", "fill_flips",
      "open_sheet", "boundary_edges", "non_manifold_edges", "non_manifold_vertices", "orientation_conflicts",
      "components", "load_ms", "save_ms", "cuts", "shells", "hierarchy_vertices", "hierarchy_final_errors",
      "hierarchy_boundary_edges"};
  const auto& keys = olsa::tools::reportKeys();
  for (const auto* schema : {&one_field, &cuts})
    for (const std::string& key : *schema) EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
}

bool writeText(const std::string& path, const std::string& text, std::string& error) {
  return olsa::io::writeFileAtomically(path, text, &error);
}

TEST(OutputTransaction, AFailingLaterWriteLeavesNothing) {
  const std::string mesh = scratch("mesh.ply"), report = scratch("report.json"), picture = scratch("picture.svg");
  std::string error;
  {
    olsa::tools::OutputTransaction files;
    ASSERT_TRUE(files.plan("output", mesh, error)) << error;
    ASSERT_TRUE(files.plan("report", report, error)) << error;
    ASSERT_TRUE(files.plan("-svg", picture, error)) << error;
    ASSERT_TRUE(files.write(mesh, [](const std::string& p, std::string& e) { return writeText(p, "mesh", e); }, error));
    ASSERT_TRUE(files.write(report, [](const std::string& p, std::string& e) { return writeText(p, "{}", e); }, error));
    EXPECT_TRUE(exists(mesh) && exists(report));
    const bool written = files.write(picture, [](const std::string&, std::string& e) {
      e = "disk full";
      return false;
    }, error);
    EXPECT_FALSE(written);
    EXPECT_EQ(error, "disk full");
    EXPECT_FALSE(exists(mesh));
    EXPECT_FALSE(exists(report));
    EXPECT_FALSE(exists(picture));
  }
  // Without commit (an exception, an early return) the destructor removes what was written.
  {
    olsa::tools::OutputTransaction files;
    ASSERT_TRUE(files.plan("output", mesh, error));
    ASSERT_TRUE(files.write(mesh, [](const std::string& p, std::string& e) { return writeText(p, "mesh", e); }, error));
  }
  EXPECT_FALSE(exists(mesh));
  // With commit everything stays.
  {
    olsa::tools::OutputTransaction files;
    ASSERT_TRUE(files.plan("output", mesh, error));
    ASSERT_TRUE(files.write(mesh, [](const std::string& p, std::string& e) { return writeText(p, "mesh", e); }, error));
    files.commit();
  }
  EXPECT_TRUE(exists(mesh));
  std::remove(mesh.c_str());
}

TEST(OutputTransaction, RefusesAMissingDirectoryAndTwoOutputsOnOnePath) {
  olsa::tools::OutputTransaction files;
  std::string error;
  EXPECT_FALSE(files.plan("report", scratch("no/such/dir/r.json"), error));
  EXPECT_NE(error.find("does not exist"), std::string::npos) << error;
  const std::string mesh = scratch("same.ply");
  ASSERT_TRUE(files.plan("output", mesh, error));
  EXPECT_FALSE(files.plan("-svg", mesh, error));
  EXPECT_NE(error.find("must differ"), std::string::npos) << error;
  // An unplanned file is never written.
  EXPECT_FALSE(files.write(scratch("unplanned.txt"), [](const std::string& p, std::string& e) { return writeText(p, "x", e); },
                           error));
  EXPECT_FALSE(exists(scratch("unplanned.txt")));
}

template <class Enum, class Parse>
void expectRoundTrip(std::initializer_list<Enum> all, const Parse& parse) {
  for (const Enum value : all) {
    const auto parsed = parse(toString(value));
    ASSERT_TRUE(parsed.has_value()) << toString(value);
    EXPECT_EQ(*parsed, value) << toString(value);
  }
  EXPECT_FALSE(parse("no such word").has_value());
  EXPECT_FALSE(parse("").has_value());
}

TEST(OptionWords, EveryEnumParsesBackFromItsWord) {
  using namespace olsa::annealing;
  using namespace olsa::surface;
  expectRoundTrip({Split::None, Split::Given, Split::HalfSpaces, Split::Patches, Split::Auto}, parseSplit);
  expectRoundTrip({Trim::Default, Trim::Never, Trim::Always}, parseTrim);
  expectRoundTrip({FrontFill::Default, FrontFill::Never, FrontFill::Always}, parseFrontFill);
  expectRoundTrip({InitMode::Random, InitMode::Greedy, InitMode::GreedyMax}, parseInitMode);
  expectRoundTrip({HeightMode::LeastSquares, HeightMode::Data}, parseHeightMode);
  expectRoundTrip({ErrorNorm::Rms, ErrorNorm::Max}, parseErrorNorm);
  expectRoundTrip({BudgetRule::Points, BudgetRule::Area}, parseBudgetRule);
  expectRoundTrip({Quality::Fast, Quality::Default, Quality::Best}, parseQuality);
  // The words of the command line and of the report.
  EXPECT_STREQ(toString(Split::HalfSpaces), "halfspaces");
  EXPECT_STREQ(toString(Split::Auto), "auto");
  EXPECT_STREQ(toString(InitMode::Greedy), "greedy");
  EXPECT_STREQ(toString(HeightMode::LeastSquares), "lsq");
  EXPECT_EQ(olsa::tools::reportSplitName(Split::Patches), "patches");
  EXPECT_EQ(olsa::tools::reportSplitName(Split::Given), "given cuts");
  EXPECT_EQ(PlaneChoice::leastSquares().describe(), "least-squares");
  EXPECT_EQ(PlaneChoice::fromPlane({0, 0, 1, 0}).describe(), "given");
  EXPECT_EQ(PlaneChoice::fromViewDirection({0, 0, 1}).describe(), "viewpoint");
}

TEST(ReconstructSettings, TheSplitWordsAndACutFile) {
  olsa::tools::ReconstructSettings s;
  std::string error;
  for (const auto& [word, split] : {std::pair<const char*, Split>{"auto", Split::Auto}, {"halfspaces", Split::HalfSpaces},
                                    {"patches", Split::Patches}}) {
    s.cuts = word;
    ASSERT_TRUE(olsa::tools::completeSettings(s, error)) << error;
    EXPECT_EQ(s.options.split, split);
  }
  const std::string file = scratch("cuts.txt");
  std::ofstream(file) << "0 0 1 0\n";
  s.cuts = file;
  ASSERT_TRUE(olsa::tools::completeSettings(s, error)) << error;
  EXPECT_EQ(s.options.split, Split::Given);
  ASSERT_EQ(s.options.cuts.size(), 1u);
  EXPECT_EQ(olsa::tools::cutsSource(s), file);
  s.cuts = scratch("missing_cuts.txt");
  EXPECT_FALSE(olsa::tools::completeSettings(s, error));
  EXPECT_NE(error.find("cannot read the cut file"), std::string::npos) << error;
}

/// olsa_reconstruct's settings from its arguments (after the input and output); false with `error`.
bool readArguments(std::vector<const char*> args, olsa::tools::ReconstructSettings& s, std::string& error) {
  olsa::tools::Options options;
  olsa::tools::declareReconstructOptions(options);
  args.insert(args.begin(), {"olsa_reconstruct", "in.xyz", "out.ply"});
  s.input = "in.xyz";
  s.output = "out.ply";
  return options.parse(static_cast<int>(args.size()), args.data(), error) && olsa::tools::readReconstructSettings(options, s, error);
}

TEST(ReconstructSettings, APresetScalesTheAutomaticStepsAndIterationsOverrideIt) {
  using olsa::annealing::Quality;
  for (const Quality q : {Quality::Fast, Quality::Default}) {
    olsa::tools::ReconstructSettings s;
    std::string error;
    ASSERT_TRUE(readArguments({"-quality", olsa::annealing::toString(q), "-vertices", "30"}, s, error)) << error;
    s.options.annealing.min_iterations = 0;  // kDefaultStepsPerVertex per vertex
    const auto result = olsa::surface::reconstruct(terrain(), s.options);
    const std::int64_t expected =
        std::llround(static_cast<double>(olsa::annealing::kDefaultStepsPerVertex * 30) * olsa::annealing::qualityFactor(q));
    EXPECT_EQ(result.requested_iterations, expected);
    olsa::tools::ReportRun run;
    const std::string report = olsa::tools::buildReport(s, result, run);
    EXPECT_NE(report.find("\n  \"quality\": \"" + std::string(olsa::annealing::toString(q)) + "\""), std::string::npos);
    EXPECT_NE(report.find("\n  \"requested_iterations\": " + std::to_string(expected) + ","), std::string::npos);
  }
  olsa::tools::ReconstructSettings s;
  std::string error;
  ASSERT_TRUE(readArguments({"-quality", "best", "-iterations", "2000", "-vertices", "30"}, s, error)) << error;
  EXPECT_EQ(olsa::surface::reconstruct(terrain(), s.options).requested_iterations, 2000);
}

TEST(ReconstructSettings, MalformedBudgetsAndPresetsAreRejected) {
  for (const char* bad : {"0", "-2", "nan", "inf", "1.5s", ""}) {
    olsa::tools::ReconstructSettings s;
    std::string error;
    EXPECT_FALSE(readArguments({"-seconds", bad}, s, error)) << bad;
  }
  olsa::tools::ReconstructSettings s;
  std::string error;
  EXPECT_FALSE(readArguments({"-quality", "superb"}, s, error));
  EXPECT_NE(error.find("-quality needs fast, default or best"), std::string::npos) << error;
  ASSERT_TRUE(readArguments({"-seconds", "2.5"}, s, error)) << error;
  EXPECT_EQ(s.options.annealing.seconds, 2.5);
}

}  // namespace
