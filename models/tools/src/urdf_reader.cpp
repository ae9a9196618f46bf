#include "aerobull/model_tools/urdf_reader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "aerobull/controller/frames.hpp"
#include "aerobull/model_tools/model_tool_error.hpp"

namespace aerobull::model_tools {
namespace {

/// Collects urdfdom's console_bridge errors instead of printing them.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

// console_bridge's output handler is process-wide
std::mutex g_console_mutex;

std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// what readUrdf accepts (README, "Input limits"); the vehicle has 13 links and 12 joints
constexpr std::uintmax_t kMaxUrdfFileBytes = std::uintmax_t{16} << 20;  // 16 MiB
constexpr int kMaxUrdfLinks = 1000;
constexpr int kMaxUrdfJoints = 1000;

// throws when the <robot> element has more than `limit` children named `element`
void checkCount(const TiXmlElement& robot, const char* element, int limit, const char* what,
                const std::string& name) {
  int count = 0;
  for (const TiXmlElement* e = robot.FirstChildElement(element); e;
       e = e->NextSiblingElement(element)) {
    ++count;
  }
  if (count > limit) {
    throw InvalidModelError(name + ": " + std::to_string(count) + " <" + element +
                            "> elements (allowed: at most " + std::to_string(limit) + " " + what +
                            ")");
  }
}

// urdfdom 3.0 passes some names it complains about to console_bridge as the printf format
// itself: a '%' in an attribute ("carbo%n", found by fuzz_urdf) crashes or writes memory inside
// urdfdom. So no attribute may hold one.
void checkNoPercent(const TiXmlElement& robot, const std::string& name) {
  std::vector<const TiXmlElement*> stack{&robot};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::string(a->Value()).find('%') != std::string::npos) {
        throw InvalidModelError(name + ":" + std::to_string(e->Row()) + ": <" + e->Value() +
                                "> attribute " + a->Name() +
                                " contains '%' (allowed: no '%'; urdfdom would read it as a "
                                "printf format)");
      }
    }
    for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      stack.push_back(c);
    }
  }
}

}  // namespace

urdf::ModelInterfaceSharedPtr readUrdfString(const std::string& xml, const std::string& name) {
  // tinyxml first: urdfdom reports broken XML without a line number
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw InvalidModelError(name + ":" + std::to_string(doc.ErrorRow()) +
                            ": XML error: " + oneLine(doc.ErrorDesc()));
  }
  if (!doc.RootElement() || std::string(doc.RootElement()->Value()) != "robot") {
    throw InvalidModelError(name + ": not a URDF (the root element must be <robot>)");
  }
  checkCount(*doc.RootElement(), "link", kMaxUrdfLinks, "links", name);
  checkCount(*doc.RootElement(), "joint", kMaxUrdfJoints, "joints", name);
  checkNoPercent(*doc.RootElement(), name);
  CapturingHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard<std::mutex> lock(g_console_mutex);
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      // urdfdom throws for some malformed numbers
      if (handler.first_error.empty()) handler.first_error = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    throw InvalidModelError(
        name + ": not a valid URDF: " +
        oneLine(handler.first_error.empty() ? "urdfdom rejected it" : handler.first_error));
  }
  return model;
}

urdf::ModelInterfaceSharedPtr readUrdf(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InvalidModelError(path + ": no such file");
  }
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxUrdfFileBytes) {
    throw InvalidModelError(path + ": " + std::to_string(bytes) + " bytes (allowed: at most " +
                            std::to_string(kMaxUrdfFileBytes) + " bytes)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidModelError(path + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return readUrdfString(text.str(), path);
}

Eigen::Matrix3d rotationMatrix(const urdf::Rotation& r) {
  const double q_wxyz[4] = {r.w, r.x, r.y, r.z};
  return controller::rotationFromWxyz(q_wxyz);
}

Eigen::Vector3d translation(const urdf::Pose& pose) {
  return {pose.position.x, pose.position.y, pose.position.z};
}

}  // namespace aerobull::model_tools
