#include "aerobull/render/camera_spec.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aerobull/render/error.hpp"

namespace aerobull::render {

namespace {

constexpr std::string_view kFreePrefix = "free";
constexpr std::string_view kTrackPrefix = "track:";
constexpr std::string_view kCameraPrefix = "camera:";
// the vehicle model's camera that follows it with the wall in view; "track" is its short name
constexpr std::string_view kTrackingCamera = "tracking";
constexpr std::string_view kTrackAlias = "track";

// MuJoCo's default free camera stands 1.5 model extents away (mjv_defaultFreeCamera).
constexpr double kDefaultDistanceExtents = 1.5;

// splits "a,b,c" into its comma-separated fields (empty fields kept, so "1,,2" is an error)
std::vector<std::string> splitFields(std::string_view text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    fields.emplace_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

double parseNumber(const std::string& field, std::string_view what, std::string_view text) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (field.empty() || end != field.c_str() + field.size() || errno != 0 || !std::isfinite(value)) {
    throw std::invalid_argument("--camera '" + std::string(text) + "': " + std::string(what) +
                                " is not a finite number ('" + field + "')");
  }
  return value;
}

// every value --camera accepts for model `m`: its cameras by name, then the generic forms
std::string validCameraValues(const mjModel* m) {
  std::string names = "valid --camera values:";
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, i);
    if (name != nullptr && name[0] != '\0') {
      names += ' ';
      names += name;
      names += ',';
    }
  }
  if (mj_name2id(m, mjOBJ_CAMERA, std::string(kTrackingCamera).c_str()) >= 0) {
    names += " track (= " + std::string(kTrackingCamera) + "),";
  }
  return names + " free, free:X,Y,Z,DIST,AZ_DEG,EL_DEG, track:BODY[,DIST,AZ_DEG,EL_DEG]";
}

}  // namespace

const char* cameraHelp() {
  return "tracking (follows the vehicle, wall in view; alias track) | side | overview | free | "
         "free:X,Y,Z,DIST,AZ_DEG,EL_DEG | track:BODY[,DIST,AZ_DEG,EL_DEG] | a model camera name; "
         "several, comma-separated (tracking,side), side by side";
}

std::vector<CameraSpec> parseCameraViews(std::string_view text) {
  // a comma starts a new view unless a number follows it (a parameter of free: or track:)
  std::vector<CameraSpec> views;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size()) {
      if (text[i] != ',') {
        continue;
      }
      const char next = i + 1 < text.size() ? text[i + 1] : '\0';
      if (std::isdigit(static_cast<unsigned char>(next)) != 0 || next == '-' || next == '+' ||
          next == '.') {
        continue;
      }
    }
    const std::string_view view = text.substr(start, i - start);
    if (view.empty() && !text.empty()) {
      throw std::invalid_argument("camera '" + std::string(text) + "': an empty view in the list");
    }
    views.push_back(parseCameraSpec(view));
    start = i + 1;
  }
  return views;
}

CameraSpec CameraSpec::defaultFree() { return CameraSpec{}; }

CameraSpec CameraSpec::named(std::string camera_name) {
  CameraSpec spec;
  spec.mode = Mode::kNamed;
  spec.name = std::move(camera_name);
  return spec;
}

CameraSpec CameraSpec::free(const std::array<double, 3>& lookat_m, double distance_m,
                            double azimuth_deg, double elevation_deg) {
  CameraSpec spec;
  spec.mode = Mode::kFree;
  spec.lookat_m = lookat_m;
  spec.distance_m = distance_m;
  spec.azimuth_deg = azimuth_deg;
  spec.elevation_deg = elevation_deg;
  return spec;
}

CameraSpec CameraSpec::tracking(std::string body_name, double distance_m, double azimuth_deg,
                                double elevation_deg) {
  CameraSpec spec;
  spec.mode = Mode::kTracking;
  spec.name = std::move(body_name);
  spec.distance_m = distance_m;
  spec.azimuth_deg = azimuth_deg;
  spec.elevation_deg = elevation_deg;
  return spec;
}

CameraSpec parseCameraSpec(std::string_view text) {
  // default free camera
  if (text.empty() || text == kFreePrefix) {
    return CameraSpec::defaultFree();
  }

  // the one short name that is not a model camera: the vehicle's tracking camera
  if (text == kTrackAlias) {
    return CameraSpec::named(std::string(kTrackingCamera));
  }

  // free camera with explicit pose
  if (text.substr(0, kFreePrefix.size() + 1) == "free:") {
    const auto fields = splitFields(text.substr(kFreePrefix.size() + 1));
    if (fields.size() != 6) {
      throw std::invalid_argument("--camera '" + std::string(text) +
                                  "': expected free:X,Y,Z,DIST,AZ_DEG,EL_DEG (6 numbers)");
    }
    return CameraSpec::free({parseNumber(fields[0], "X", text), parseNumber(fields[1], "Y", text),
                             parseNumber(fields[2], "Z", text)},
                            parseNumber(fields[3], "DIST", text),
                            parseNumber(fields[4], "AZ_DEG", text),
                            parseNumber(fields[5], "EL_DEG", text));
  }

  // tracking camera
  if (text.substr(0, kTrackPrefix.size()) == kTrackPrefix) {
    const auto fields = splitFields(text.substr(kTrackPrefix.size()));
    if (fields[0].empty() || (fields.size() != 1 && fields.size() != 4)) {
      throw std::invalid_argument("--camera '" + std::string(text) +
                                  "': expected track:BODY or track:BODY,DIST,AZ_DEG,EL_DEG");
    }
    CameraSpec spec = CameraSpec::tracking(fields[0]);
    if (fields.size() == 4) {
      spec.distance_m = parseNumber(fields[1], "DIST", text);
      spec.azimuth_deg = parseNumber(fields[2], "AZ_DEG", text);
      spec.elevation_deg = parseNumber(fields[3], "EL_DEG", text);
    }
    return spec;
  }

  // model camera, with or without the explicit prefix
  if (text.substr(0, kCameraPrefix.size()) == kCameraPrefix) {
    text.remove_prefix(kCameraPrefix.size());
    if (text.empty()) {
      throw std::invalid_argument("--camera 'camera:': missing camera name");
    }
  }
  return CameraSpec::named(std::string(text));
}

mjvCamera resolveCamera(const mjModel* m, const CameraSpec& spec) {
  mjvCamera cam;
  mjv_defaultFreeCamera(m, &cam);
  const double default_distance = kDefaultDistanceExtents * m->stat.extent;

  switch (spec.mode) {
    case CameraSpec::Mode::kDefaultFree:
      break;
    case CameraSpec::Mode::kFree:
      cam.type = mjCAMERA_FREE;
      for (int i = 0; i < 3; ++i) {
        cam.lookat[i] = spec.lookat_m[static_cast<std::size_t>(i)];
      }
      cam.distance = spec.distance_m > 0 ? spec.distance_m : default_distance;
      cam.azimuth = spec.azimuth_deg;
      cam.elevation = spec.elevation_deg;
      break;
    case CameraSpec::Mode::kNamed: {
      const int id = mj_name2id(m, mjOBJ_CAMERA, spec.name.c_str());
      if (id < 0) {
        throw RenderError("camera '" + spec.name + "' not found in the model (" +
                          validCameraValues(m) + ")");
      }
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
      break;
    }
    case CameraSpec::Mode::kTracking: {
      const int id = mj_name2id(m, mjOBJ_BODY, spec.name.c_str());
      if (id < 0) {
        throw RenderError("tracking camera: body '" + spec.name + "' not found in the model");
      }
      cam.type = mjCAMERA_TRACKING;
      cam.trackbodyid = id;
      cam.distance = spec.distance_m > 0 ? spec.distance_m : default_distance;
      cam.azimuth = spec.azimuth_deg;
      cam.elevation = spec.elevation_deg;
      break;
    }
  }
  return cam;
}

}  // namespace aerobull::render
