// A sweep's state on disk: DIR/points/<id>/status.json per finished point (written atomically:
// a point is done exactly when its status exists), and DIR/results.csv collected from them.
#include <fstream>
#include <sstream>

#include "cmd_sweep.h"
#include "golden/errors.h"
#include "golden/output_files.h"

namespace stereovp::sweep {

namespace fs = std::filesystem;

fs::path point_dir(const fs::path& out, const Point& p) { return out / "points" / p.id; }

bool point_done(const fs::path& out, const Point& p) { return fs::exists(point_dir(out, p) / "status.json"); }

std::string read_text(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_atomically(const fs::path& path, const std::string& text) {
  // Readers see the old file or the whole new one (golden/output_files.h).
  write_text_file(path, text);
}

void write_status(const fs::path& out, const Point& p, const PointStatus& s) {
  const nlohmann::json j = {{"id", p.id},       {"index", p.index},         {"seed", p.seed},
                            {"settings", nlohmann::json::parse(p.settings.dump())},
                            {"exit_status", s.exit_status}, {"failed", s.failed}, {"error", s.error},
                            {"wall_s", s.wall_s}};
  write_atomically(point_dir(out, p) / "status.json", j.dump(2) + "\n");
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_value(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return csv_field(v.get<std::string>());
  return csv_field(v.dump());
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream f(path);
  if (!f) return nullptr;
  return nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
}

}  // namespace

std::pair<std::size_t, std::size_t> write_results(const Spec& spec, const std::vector<Point>& points,
                                                  const fs::path& out) {
  std::ostringstream csv;
  csv << "id";
  const std::vector<std::string> keys = spec.swept_keys();
  for (const auto& k : keys) csv << "," << csv_field(k);
  for (const auto& m : spec.metrics) csv << "," << csv_field(m);
  csv << ",exit_status,error,wall_s\n";
  std::size_t done = 0, failed = 0;
  const char* output = spec.command == "contention" ? "contention.json" : "stats.json";
  for (const Point& p : points) {
    const nlohmann::json status = read_json(point_dir(out, p) / "status.json");
    if (!status.is_object()) continue;
    ++done;
    failed += status.value("failed", false) ? 1 : 0;
    const nlohmann::json doc = read_json(point_dir(out, p) / output);
    csv << p.id;
    for (const auto& k : keys) csv << "," << csv_value(nlohmann::json::parse(p.settings[k].dump()));
    for (const auto& m : spec.metrics) csv << "," << csv_value(doc.is_discarded() ? nullptr : metric_value(doc, m));
    csv << "," << status.value("exit_status", -1) << "," << csv_field(status.value("error", "")) << ","
        << status.value("wall_s", 0.0) << "\n";
  }
  write_atomically(out / "results.csv", csv.str());
  return {done, failed};
}

}  // namespace stereovp::sweep
