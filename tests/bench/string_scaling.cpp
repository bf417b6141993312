// ves_string_scaling: how the string engine's cost grows with the grid (Np points per main
// tether) and the rig (Nw main tethers), for the table of docs/performance.md. For every
// (Np, Nw) it builds the Table 1 rig in steady spin under the constant solar wind, advances it in
// dt_flightalgo chunks of 5 s until --min-wall seconds of wall time have passed (after one
// warm-up chunk), and prints ns per point-step, x real time, the cost per simulated second
// relative to the first row over the explicit scheme's expected order Nw Np^2, and, with two
// thread counts, their speed ratio measured in the same run.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace {

const char* const kUsage =
    "usage: ves_string_scaling [--np LIST] [--nw LIST] [--threads LIST] [--environment 0|1]\n"
    "                          [--min-wall SECONDS] [--help]\n"
    "  --np LIST          points per main tether, comma separated (default 15,30,60,120)\n"
    "  --nw LIST          main tethers, comma separated (default 12,70,200)\n"
    "  --threads LIST     OpenMP thread counts, comma separated (default 1,2); the first is the\n"
    "                     reference of the speed ratio column\n"
    "  --environment 0|1  1: electric and thermal models on at their default cadences\n"
    "                     (default 0: mechanics and E-sail force only)\n"
    "  --min-wall S       wall time per measurement [s] (default 1)\n"
    "Prints one Markdown table row per (Np, Nw, threads). Run it on an idle machine and report\n"
    "the load (uptime) with the figures.\n";

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr, "ves_string_scaling: %s\n%s", what.c_str(), kUsage);
  std::exit(2);
}

std::vector<int> parse_list(const char* option, const char* text, int min_value) {
  std::vector<int> out;
  std::string s(text);
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? comma : comma - start);
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < min_value || v > 100000)
      usage_error(std::string(option) + ": '" + item +
                  "' is not an integer >= " + std::to_string(min_value) + " (in '" + s + "')");
    out.push_back(static_cast<int>(v));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

struct Measurement {
  double ns_per_point_step = 0.0;
  double x_realtime = 0.0;
  double dt_s = 0.0;
  long points = 0;
};

Measurement measure(int np, int nw, int threads, bool environment, double min_wall_s) {
  omp_set_num_threads(threads);
  ves::StringRigParams p;  // Table 1 defaults
  p.Np = np;
  p.Nw = nw;
  p.t_forced_spinup = 0.0;  // steady spin from the start
  p.omp_min_nodes = threads > 1 ? 0 : 1L << 40;
  p.electric_model = environment;
  p.thermal_model = environment;
  ves::StringRig rig(p);
  const double chunk_s = 5.0;                // dt_flightalgo
  rig.advance_to(rig.get_time() + chunk_s);  // warm-up
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  long steps = 0;
  double simulated_s = 0.0, wall_s = 0.0;
  do {
    steps += rig.advance_to(rig.get_time() + chunk_s);
    simulated_s += chunk_s;
    wall_s = std::chrono::duration<double>(clock::now() - start).count();
  } while (wall_s < min_wall_s);
  Measurement m;
  m.points = static_cast<long>(rig.state().x.size());
  m.ns_per_point_step = wall_s * 1e9 / (static_cast<double>(steps) * static_cast<double>(m.points));
  m.x_realtime = simulated_s / wall_s;
  m.dt_s = simulated_s / static_cast<double>(steps);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> nps{15, 30, 60, 120}, nws{12, 70, 200}, thread_counts{1, 2};
  bool environment = false;
  double min_wall_s = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    const bool known =
        a == "--np" || a == "--nw" || a == "--threads" || a == "--environment" || a == "--min-wall";
    if (!known)
      usage_error("unknown option '" + a + "' (options: --np --nw --threads --environment " +
                  "--min-wall --help)");
    if (i + 1 >= argc) usage_error("option '" + a + "' needs a value");
    const char* v = argv[++i];
    if (a == "--np") {
      nps = parse_list("--np", v, 2);
    } else if (a == "--nw") {
      nws = parse_list("--nw", v, 1);
    } else if (a == "--threads") {
      thread_counts = parse_list("--threads", v, 1);
    } else if (a == "--environment") {
      if (std::strcmp(v, "0") != 0 && std::strcmp(v, "1") != 0)
        usage_error(std::string("--environment: '") + v + "' must be 0 or 1");
      environment = v[0] == '1';
    } else {  // --min-wall
      char* end = nullptr;
      min_wall_s = std::strtod(v, &end);
      if (*end != '\0' || !(min_wall_s > 0.0) || min_wall_s > 3600.0)
        usage_error(std::string("--min-wall: '") + v + "' must be a time in (0, 3600] s");
    }
  }
  std::printf("string engine, explicit scheme, environment %s, Table 1 rig otherwise\n\n",
              environment ? "on (electric + thermal)" : "off (mechanics + E-sail force)");
  std::printf(
      "| Np | Nw | points | dt [s] | threads | ns/point-step | x real time | cost/s / (Nw Np^2), "
      "rel. | speed vs %d thread(s) |\n|---|---|---|---|---|---|---|---|---|\n",
      thread_counts.front());
  double reference_cost = 0.0;  // wall seconds per simulated second / (Nw Np^2), first row
  for (int np : nps)
    for (int nw : nws) {
      double first_x = 0.0;
      for (size_t t = 0; t < thread_counts.size(); ++t) {
        const Measurement m = measure(np, nw, thread_counts[t], environment, min_wall_s);
        const double cost = 1.0 / m.x_realtime / (double(nw) * double(np) * double(np));
        if (reference_cost == 0.0) reference_cost = cost;
        if (t == 0) first_x = m.x_realtime;
        std::printf("| %d | %d | %ld | %.4f | %d | %.2f | %.0f | %.2f | %.2f |\n", np, nw, m.points,
                    m.dt_s, thread_counts[t], m.ns_per_point_step, m.x_realtime,
                    cost / reference_cost, m.x_realtime / first_x);
        std::fflush(stdout);
      }
    }
  return 0;
}
