#include "coordination/experiments/run_record.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/config/atomic_file.hpp"

namespace icosa::coordination::experiments {
namespace {

// JSON has no NaN or infinity: they are written as null and read back as NaN.
nlohmann::ordered_json number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

double read_number(const nlohmann::json& json) {
  return json.is_null() ? std::numeric_limits<double>::quiet_NaN() : json.get<double>();
}

nlohmann::ordered_json numbers(const std::vector<double>& values) {
  nlohmann::ordered_json array = nlohmann::ordered_json::array();
  for (const double v : values) array.push_back(number(v));
  return array;
}

std::vector<double> read_numbers(const nlohmann::json& json) {
  std::vector<double> values;
  values.reserve(json.size());
  for (const auto& v : json) values.push_back(read_number(v));
  return values;
}

}  // namespace

nlohmann::ordered_json to_json(const RunRecord& record) {
  nlohmann::ordered_json json;
  json["variant"] = record.variant;
  json["run_index"] = record.run_index;
  json["seed"] = record.seed;
  json["fingerprint"] = record.fingerprint;
  json["wall_s"] = record.wall_s;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [name, value] : record.result.metrics) metrics[name] = number(value);
  json["metrics"] = metrics;
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (const Curve& curve : record.result.curves) {
    nlohmann::ordered_json c;
    c["name"] = curve.name;
    c["x"] = numbers(curve.x);
    c["y"] = numbers(curve.y);
    curves.push_back(c);
  }
  json["curves"] = curves;
  return json;
}

RunRecord run_record_from_json(const nlohmann::json& json) {
  try {
    RunRecord record;
    record.variant = json.at("variant").get<std::string>();
    record.run_index = json.at("run_index").get<int>();
    record.seed = json.at("seed").get<std::uint64_t>();
    record.fingerprint = json.at("fingerprint").get<std::string>();
    record.wall_s = json.value("wall_s", 0.0);
    for (const auto& [name, value] : json.at("metrics").items()) {
      record.result.metrics[name] = read_number(value);
    }
    for (const auto& c : json.at("curves")) {
      Curve curve;
      curve.name = c.at("name").get<std::string>();
      curve.x = read_numbers(c.at("x"));
      curve.y = read_numbers(c.at("y"));
      if (curve.x.size() != curve.y.size()) throw std::runtime_error("curve x and y differ");
      record.result.curves.push_back(std::move(curve));
    }
    return record;
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(std::string("malformed run record: ") + error.what());
  }
}

std::string variant_folder_name(const std::string& variant) {
  std::string name = variant;
  for (char& c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '+' || c == '=' || c == '-';
    if (!keep) c = '_';
  }
  if (name.empty() || name == "." || name == "..") name = "_" + name;
  return name;
}

std::filesystem::path run_record_path(const std::filesystem::path& out_dir,
                                      const std::string& variant, int run_index) {
  return out_dir / "runs" / variant_folder_name(variant) /
         ("run_" + std::to_string(run_index) + ".json");
}

void save_run_record(const std::filesystem::path& file, const RunRecord& record) {
  sim::config::write_file_atomically(file, to_json(record).dump() + "\n");
}

std::optional<RunRecord> load_run_record(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return std::nullopt;
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  try {
    return run_record_from_json(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace icosa::coordination::experiments
