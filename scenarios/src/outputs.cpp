#include "aerobull/scenarios/outputs.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "phase_metrics_json.hpp"

namespace aerobull::scenarios {
namespace {

void appendNumber(std::string& out, double v, int decimals) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  // a value that rounds to zero prints as 0, never "-0.000" (a plate at rest is ~-1e-6 m)
  out += (buf[0] == '-' && std::strtod(buf, nullptr) == 0.0) ? buf + 1 : buf;
}

// rows are written in blocks of about this size: few system calls, little memory
constexpr std::size_t kWriteBufferBytes = 1 << 20;

std::string temporaryPathFor(const std::string& path) {
  const std::filesystem::path final_path(path);
  return (final_path.parent_path() /
          ("." + final_path.filename().string() + ".tmp" + std::to_string(getpid())))
      .string();
}

std::string timeseriesHeader() {
  std::string out =
      "time_s,phase,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,roll_ref_deg,pitch_ref_deg,"
      "yaw_ref_deg,attitude_error_deg,plate_m,plate_ref_m,tilt_deg,tilt_ref_deg,delta_p_m,"
      "force_N,friction_N,contact";
  for (int i = 1; i <= 8; ++i) out += ",rotor" + std::to_string(i) + "_ratio";
  out += ",saturated\n";
  return out;
}

void appendTimeseriesRow(std::string& out, const Sample& s) {
  appendNumber(out, s.time_s, 3);
  out += ',' + std::to_string(s.phase);
  for (double v : s.position_m) appendNumber(out += ',', v, 5);
  for (double v : s.attitude_deg) appendNumber(out += ',', v, 4);
  for (double v : s.attitude_ref_deg) appendNumber(out += ',', v, 4);
  appendNumber(out += ',', s.attitude_error_deg, 4);
  appendNumber(out += ',', s.plate_m, 5);
  appendNumber(out += ',', s.plate_ref_m, 5);
  appendNumber(out += ',', s.tilt_deg, 4);
  appendNumber(out += ',', s.tilt_ref_deg, 4);
  appendNumber(out += ',', s.delta_p_m, 3);
  appendNumber(out += ',', s.force_N, 4);
  appendNumber(out += ',', s.friction_N, 4);
  out += s.contact ? ",1" : ",0";
  for (double v : s.rotor_ratio) appendNumber(out += ',', v, 4);
  out += ',' + std::to_string(s.saturated) + '\n';
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path final_path(path);
  const fs::path tmp = temporaryPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error(path + ": cannot write (check the folder exists and is writable)");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignore;
      fs::remove(tmp, ignore);
      throw std::runtime_error(path + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, final_path, ec);
  if (ec) {
    const std::string why = ec.message();  // before remove() reuses ec
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename into place: " + why);
  }
}

std::string timeseriesCsv(const RunRecord& record) {
  std::string out = timeseriesHeader();
  out.reserve(record.samples.size() * 260);
  for (const Sample& s : record.samples) appendTimeseriesRow(out, s);
  return out;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path)
    : path_(path), tmp_(temporaryPathFor(path)), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_)
    throw std::runtime_error(path + ": cannot write (check the folder exists and is writable)");
  buffer_ = timeseriesHeader();
}

TimeseriesWriter::~TimeseriesWriter() {
  if (finished_) return;
  out_.close();
  std::error_code ignore;
  std::filesystem::remove(tmp_, ignore);
}

void TimeseriesWriter::write(const Sample& s) {
  appendTimeseriesRow(buffer_, s);
  if (buffer_.size() >= kWriteBufferBytes) flushBuffer();
}

void TimeseriesWriter::flushBuffer() {
  out_ << buffer_;
  buffer_.clear();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
}

void TimeseriesWriter::finish() {
  flushBuffer();
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot rename into place: " + ec.message());
  finished_ = true;
}

std::string summaryJson(const Scenario& scenario, const RunRecord& record,
                        const std::string& model_hash) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["seed"] = scenario.seed;
  j["model_hash"] = model_hash;
  // which plant the options start from: the shipped file's name (not its path, which depends on
  // where the data is installed) or the paper's ideal plant
  j["plant_base"] = scenario.plant_base_path.empty()
                        ? std::string("ideal")
                        : std::filesystem::path(scenario.plant_base_path).filename().string();
  j["completed"] = record.failure == Failure::kNone;
  j["failure"] = failureName(record.failure);
  if (!record.failure_detail.empty()) j["failure_detail"] = record.failure_detail;
  j["stable"] = !record.anyUnstable();
  nlohmann::ordered_json phases = nlohmann::ordered_json::array();
  for (const PhaseMetrics& p : record.phases) {
    phases.push_back(phaseMetricsJson(p, PhaseJsonPrecision::kMicro));
  }
  j["phases"] = phases;
  return j.dump(2) + "\n";
}

std::string bytesHash(const void* bytes, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace aerobull::scenarios
