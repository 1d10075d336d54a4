// The sweep specification parser (platform/cmd_sweep_spec.cpp): the input is a spec file.
// Properties: a bad spec is an InputError and nothing else; a spec that loads expands to the
// number of points it declares, with distinct ids, the same points on a second expansion (ids and
// seeds are deterministic: --resume relies on it), and every point either passes the child
// command's checks or is refused with an InputError (`sweep --dry-run`).
#include <fstream>
#include <set>
#include <string>

#include "cmd_sweep.h"
#include "fuzz_input.h"
#include "golden/errors.h"

namespace {

using stereovp::fuzz::broken;
namespace sweep = stereovp::sweep;

// Points expanded per input at most: larger specs are still parsed, not expanded (speed only).
constexpr std::size_t kMaxExpanded = 2000;

std::size_t declared_points(const sweep::Spec& s) {
  std::size_t n = s.random.empty() ? 1 : s.random_count;
  for (const auto& g : s.grid) n *= g.second.size();
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = stereovp::fuzz::scratch_path("spec.json");
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  sweep::Spec spec;
  try {
    spec = sweep::load_spec(path);
  } catch (const stereovp::InputError&) {
    return 0;
  } catch (const std::exception& e) {
    broken(std::string("load_spec threw something other than InputError: ") + e.what());
  }
  const std::size_t n = declared_points(spec);
  if (n == 0) broken("a spec that loads declares no point");
  if (n > kMaxExpanded) return 0;
  try {
    const auto points = sweep::expand(spec);
    if (points.size() != n) broken("expand() made " + std::to_string(points.size()) + " points, the spec declares " + std::to_string(n));
    std::set<std::string> ids;
    for (const auto& p : points)
      if (!ids.insert(p.id).second) broken("point id " + p.id + " twice");
    const auto again = sweep::expand(spec);
    for (std::size_t i = 0; i < n; ++i)
      if (again[i].id != points[i].id || again[i].seed != points[i].seed || again[i].settings != points[i].settings)
        broken("a second expansion differs at point " + points[i].id);
    try {
      sweep::validate_points(spec, points);
    } catch (const stereovp::InputError&) {
      return 0;  // a point the child command would refuse: --dry-run says which
    }
    for (const auto& p : points) {
      (void)sweep::point_args(spec, p, "/tmp/p");
      (void)sweep::point_config(spec, p);
    }
  } catch (const std::exception& e) {
    broken(std::string("a loaded spec fails on: ") + e.what());
  }
  return 0;
}
