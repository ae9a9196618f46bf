// `aerobull model check URDF MJCF`, `aerobull model import URDF --out DIR` and
// `aerobull model convert-meshes SRC_DIR --out DIR`: keeping the vehicle's URDF and MJCF
// consistent, and bringing URDFs and CAD meshes into MuJoCo 2.2 (models/tools, urdfdom + assimp).
// Without the model tools the subcommands do not exist.
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "commands.hpp"

#ifdef AEROBULL_WITH_MODEL_TOOLS
#include <algorithm>
#include <memory>

#include "aerobull/model_tools/description_check.hpp"
#include "aerobull/model_tools/description_summary.hpp"
#include "aerobull/model_tools/mesh_conversion.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"
#include "aerobull/model_tools/urdf_import.hpp"
#include "aerobull/model_tools/urdf_reader.hpp"
#include "aerobull/sim/model_loader.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#endif

namespace aerobull::app {

#ifdef AEROBULL_WITH_MODEL_TOOLS
namespace {

/// The package the shipped URDF's meshes live in (package://aerobull_models/meshes/...).
constexpr const char* kShippedPackage = "aerobull_models";

// a folder given as a model file: the readers would say "no such file"
bool refuseDirectory(const char* command, const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) return false;
  std::cerr << "aerobull model " << command << ": " << path << ": is a directory, not " << what
            << "\n";
  return true;
}

int checkModels(const std::string& urdf_path, const std::string& mjcf_path) {
  using namespace model_tools;
  if (refuseDirectory("check", urdf_path, "a URDF file") ||
      refuseDirectory("check", mjcf_path, "an MJCF file")) {
    return kExitInvalidInput;
  }
  try {
    const urdf::ModelInterfaceSharedPtr urdf = readUrdf(urdf_path);
    sim::ModelPtr mjcf;
    try {
      mjcf = sim::loadModel(mjcf_path);
    } catch (const sim::ModelLoadError& e) {
      throw InvalidModelError(e.what());
    }
    const SummaryRequest request = vehicleCheckRequest();
    const DescriptionSummary a = summarizeUrdf(*urdf, request, urdf_path);
    const DescriptionSummary b = summarizeMjcf(mjcf.get(), a.root, request, mjcf_path);
    const std::vector<CheckRow> rows = compareDescriptions(a, b);
    std::cout << formatCheckTable(rows);
    const auto failed =
        std::count_if(rows.begin(), rows.end(), [](const CheckRow& r) { return !r.ok; });
    if (failed > 0) {
      std::cerr << "aerobull model check: " << urdf_path << " and " << mjcf_path << " disagree in "
                << failed << " of " << rows.size() << " rows\n";
      return kExitUnstable;
    }
    std::cout << "\nall " << rows.size() << " rows agree\n";
    return kExitOk;
  } catch (const InvalidModelError& e) {
    std::cerr << "aerobull model check: " << e.what() << "\n";
    return kExitInvalidInput;
  }
}

struct ImportArgs {
  std::string urdf, out;
  std::vector<std::string> packages;  // NAME=DIR
  std::vector<std::string> package_path;
  bool floating = false, force = false;
};

int importModel(const Paths& paths, const ImportArgs& args) {
  using namespace model_tools;
  if (refuseDirectory("import", args.urdf, "a URDF file")) return kExitInvalidInput;
  ImportOptions options;
  options.urdf_path = args.urdf;
  options.out_dir = args.out;
  options.replace = args.force;
  options.mjcf.floating_base = args.floating;
  options.search.packages[kShippedPackage] = paths.models_dir;
  for (const std::string& mapping : args.packages) {
    const std::size_t eq = mapping.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == mapping.size()) {
      std::cerr << "aerobull model import: --package " << mapping << ": expected NAME=DIR\n";
      return kExitInvalidInput;
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(mapping.substr(eq + 1), ec)) {
      std::cerr << "aerobull model import: --package " << mapping << ": " << mapping.substr(eq + 1)
                << " is not a folder (allowed: NAME=DIR with DIR an existing folder)\n";
      return kExitInvalidInput;
    }
    options.search.packages[mapping.substr(0, eq)] = mapping.substr(eq + 1);
  }
  options.search.package_path = args.package_path;
  for (const std::string& dir : packagePathFromEnvironment()) {
    options.search.package_path.push_back(dir);
  }
  try {
    const ImportResult r = importUrdf(options);
    std::cout << "wrote " << r.mjcf_path << " (" << r.bodies << " bodies, " << r.joints
              << " joints, " << r.meshes << " meshes)\n";
    return kExitOk;
  } catch (const InvalidModelError& e) {
    std::cerr << "aerobull model import: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "aerobull model import: " << sim::oneLine(e.what()) << "\n";
    return kExitCouldNotRun;
  }
}

int convertMeshes(const std::string& source_dir, const std::string& out_dir) {
  using namespace model_tools;
  // a file where the folder goes: the converter would say "no such folder"
  std::error_code ec;
  if (std::filesystem::exists(source_dir, ec) && !std::filesystem::is_directory(source_dir, ec)) {
    std::cerr << "aerobull model convert-meshes: " << source_dir
              << ": is a file, not a folder of meshes\n";
    return kExitInvalidInput;
  }
  try {
    const std::vector<FolderConversion> done = convertMeshFolder(source_dir, out_dir);
    int vertices = 0, triangles = 0;
    for (const FolderConversion& c : done) {
      std::cout << "wrote " << c.destination << " (" << c.stats.vertices << " vertices, "
                << c.stats.triangles << " triangles)\n";
      vertices += c.stats.vertices;
      triangles += c.stats.triangles;
    }
    std::cout << done.size() << " meshes, " << vertices << " vertices, " << triangles
              << " triangles\n";
    return kExitOk;
  } catch (const InvalidModelError& e) {
    std::cerr << "aerobull model convert-meshes: " << e.what() << "\n";
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << "aerobull model convert-meshes: " << sim::oneLine(e.what()) << "\n";
    return kExitCouldNotRun;
  }
}

}  // namespace

CommandRunner registerModelCommands(CLI::App& app, const Paths& paths) {
  auto* model = app.add_subcommand("model", "check and import robot descriptions (URDF, MJCF)");
  model->require_subcommand(1);

  struct State {
    std::string check_urdf, check_mjcf;
    ImportArgs import;
    std::string convert_source, convert_out;
  };
  auto state = std::make_shared<State>();

  auto* check = model->add_subcommand(
      "check",
      "compare a URDF with an MJCF: masses, inertia at l = 0 and 0.18 m, joints, rotor "
      "frames, EE (exit 1 when they disagree)");
  check->add_option("urdf", state->check_urdf, "URDF file")->required();
  check->add_option("mjcf", state->check_mjcf, "MJCF file")->required();

  auto* import = model->add_subcommand(
      "import",
      "convert a URDF and its meshes into an MJCF MuJoCo 2.2 loads (DIR/NAME.xml, "
      "DIR/meshes/*.obj)");
  import->add_option("urdf", state->import.urdf, "URDF file")->required();
  import->add_option("--out", state->import.out, "output folder (written atomically)")
      ->required()
      ->check(nonEmptyPath());
  import->add_option("--package", state->import.packages,
                     "NAME=DIR: where package://NAME/ points (repeatable; aerobull_models is the "
                     "models folder by default)");
  import->add_option("--package-path", state->import.package_path,
                     "folder searched for package://NAME as DIR/NAME, DIR/share/NAME or DIR with "
                     "a package.xml named NAME (repeatable; ROS_PACKAGE_PATH, AMENT_PREFIX_PATH "
                     "are searched after)");
  import->add_flag("--floating-base", state->import.floating, "give the root body a free joint");
  import->add_flag("--force", state->import.force, "replace a non-empty output folder");

  auto* convert = model->add_subcommand(
      "convert-meshes",
      "convert every mesh file of a folder (PLY, STL, DAE, ...) to OBJ for MuJoCo 2.2, as import "
      "does: how models/meshes/obj is made from models/meshes");
  convert->add_option("source", state->convert_source, "folder of source meshes")->required();
  convert->add_option("--out", state->convert_out, "output folder (STEM.obj per source)")
      ->required()
      ->check(nonEmptyPath());

  return [check, import, convert, state, paths]() -> int {
    if (*check) return checkModels(state->check_urdf, state->check_mjcf);
    if (*import) return importModel(paths, state->import);
    if (*convert) return convertMeshes(state->convert_source, state->convert_out);
    return -1;
  };
}

#else

CommandRunner registerModelCommands(CLI::App& /*app*/, const Paths& /*paths*/) {
  return [] { return -1; };
}

#endif

}  // namespace aerobull::app
