#include "campaign_plan.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "io/event_script.hpp"
#include "io/options.hpp"
#include "physics/common/number_text.hpp"
#include "shell_words.hpp"

namespace ves::campaign {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): a portable hash of (seed, draw, option) to 64 bits,
// so a draw's values do not depend on the standard library or on the other draws.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A uniform number in (0, 1) from 53 random bits.
double unit_uniform(std::uint64_t seed, std::uint64_t draw, std::uint64_t option,
                    std::uint64_t stream) {
  const std::uint64_t h =
      splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ draw) ^ option) ^ stream);
  return (double(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double draw_value(const Dispersion& d, std::uint64_t seed, int draw, int option_index) {
  const double u1 = unit_uniform(seed, std::uint64_t(draw), std::uint64_t(option_index), 0);
  if (d.kind == Dispersion::Kind::kUniform) return d.a + (d.b - d.a) * u1;
  // Box-Muller (Box & Muller 1958): a standard normal from two uniforms.
  const double u2 = unit_uniform(seed, std::uint64_t(draw), std::uint64_t(option_index), 1);
  const double pi = 3.14159265358979323846;
  return d.a + d.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
}

// sim_node's own checks of one run's options; "" when they pass.
std::string check_run_options(const std::vector<NamedValue>& options,
                              const std::vector<std::string>& origins) {
  try {
    io::Options o;
    for (std::size_t i = 0; i < options.size(); ++i)
      o.set(options[i].first, options[i].second, origins[i]);
    o.validate_combinations();
    const io::SimOptions v = o.values();
    if (!v.eventfile.empty() && !o.is_default("eventfile")) {
      const io::EventScript script = io::load_event_script(v.eventfile, true);
      if (v.engine != "bodies") script.check_tether_indices(v.Nw);
    }
    return "";
  } catch (const io::OptionError& e) {
    return e.what();
  } catch (const io::EventScriptError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace

Plan make_plan(const CampaignFile& c, const Programs& programs) {
  Plan plan{c, programs, {}, {}};
  for (const Axis& a : c.axes) plan.parameter_names.push_back(a.option);
  for (const Dispersion& d : c.dispersions) plan.parameter_names.push_back(d.option);
  if (c.draws > 1) plan.parameter_names.push_back("draw");

  std::size_t combinations = 1;
  for (const Axis& a : c.axes) combinations *= a.values.size();
  const int draws = std::max(c.draws, 1);
  const int domain_count = c.last_domain_id - c.first_domain_id + 1;
  for (std::size_t combo = 0; combo < combinations; ++combo) {
    // Mixed-radix digits of `combo`, the last axis fastest.
    std::vector<std::size_t> digit(c.axes.size());
    std::size_t rest = combo;
    for (std::size_t i = c.axes.size(); i-- > 0;) {
      digit[i] = rest % c.axes[i].values.size();
      rest /= c.axes[i].values.size();
    }
    for (int draw = 0; draw < draws; ++draw) {
      PlannedRun run;
      run.id = int(plan.runs.size());
      std::vector<std::string> origins;
      for (const SettingLine& b : c.base) {
        run.options.push_back({b.name, b.value});
        origins.push_back(b.origin);
      }
      for (std::size_t i = 0; i < c.axes.size(); ++i) {
        const NamedValue nv{c.axes[i].option, c.axes[i].values[digit[i]]};
        run.parameters.push_back(nv);
        run.options.push_back(nv);
        origins.push_back(c.axes[i].origin);
      }
      for (std::size_t i = 0; i < c.dispersions.size(); ++i) {
        const NamedValue nv{
            c.dispersions[i].option,
            exact_number_text(draw_value(c.dispersions[i], c.random_seed, draw, int(i)))};
        run.parameters.push_back(nv);
        run.options.push_back(nv);
        origins.push_back(c.dispersions[i].origin + " (draw " + std::to_string(draw) + ")");
      }
      if (c.draws > 1) run.parameters.push_back({"draw", std::to_string(draw)});
      run.domain_id = c.first_domain_id + run.id % domain_count;
      run.partition = c.partition + "_" + std::to_string(run.id);
      run.invalid_reason = check_run_options(run.options, origins);
      if (run.invalid_reason.empty() && c.flight == FlightPlacement::kLockstep) {
        for (const NamedValue& o : run.options)
          if ((o.first == "model" && !o.second.empty()) ||
              (o.first == "engine" && o.second == "bodies"))
            run.invalid_reason =
                "flight = lockstep needs the string engine (a Lua model has no "
                "flight interface)";
      }
      plan.runs.push_back(run);
    }
  }
  return plan;
}

std::string run_folder(const Plan& plan, int id) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d", id);
  return (std::filesystem::path(plan.campaign.output_dir) / "runs" / name).string();
}

std::vector<std::string> sim_node_arguments(const Plan& plan, const PlannedRun& run,
                                            bool restore_from_checkpoint) {
  const bool lockstep = plan.campaign.flight == FlightPlacement::kLockstep;
  std::vector<std::string> args = {plan.programs.sim_node};
  if (restore_from_checkpoint)
    args.push_back("--restore=run.checkpoint.nc");
  else
    args.push_back("--output=run");
  args.push_back("--domain_id=" + std::to_string(run.domain_id));
  args.push_back("--partition=" + run.partition);
  args.push_back(std::string("--pacing=") + (lockstep ? "lockstep" : "free"));
  if (restore_from_checkpoint) return args;  // the rest comes from the checkpoint
  if (!lockstep) args.push_back("--algorithm=" + plan.campaign.flight_algorithm);
  for (const NamedValue& o : run.options) args.push_back("--" + o.first + "=" + o.second);
  return args;
}

std::vector<std::string> flight_node_arguments(const Plan& plan, const PlannedRun& run) {
  return {plan.programs.flight_node,
          "--algorithm",
          plan.campaign.flight_algorithm,
          "--domain_id",
          std::to_string(run.domain_id),
          "--partition",
          run.partition,
          "--wait-timeout",
          "120",
          "--quiet"};
}

std::string run_command_text(const Plan& plan, const PlannedRun& run) {
  std::string text = "cd " + shell_word(run_folder(plan, run.id)) + " && ";
  if (plan.campaign.flight == FlightPlacement::kLockstep)
    text += shell_line(flight_node_arguments(plan, run)) + " & ";
  return text + shell_line(sim_node_arguments(plan, run, false));
}

std::string plan_text(const Plan& plan) {
  const CampaignFile& c = plan.campaign;
  std::ostringstream out;
  int invalid = 0;
  for (const PlannedRun& r : plan.runs) invalid += r.invalid_reason.empty() ? 0 : 1;
  out << "campaign " << c.name << ": " << plan.runs.size() << " runs";
  if (invalid > 0) out << " (" << invalid << " with options sim_node refuses, below)";
  out << "\n  file       " << c.path << "\n  outputs    " << c.output_dir << "/runs/NNNN\n";
  out << "  flight     "
      << (c.flight == FlightPlacement::kLockstep ? "lockstep, a flight_node per run" : "in-process")
      << ", algorithm " << c.flight_algorithm << "\n";
  out << "  DDS        domain ids " << c.first_domain_id << "-" << c.last_domain_id
      << ", partitions " << c.partition << "_ID\n";
  out << "  sim_node   " << plan.programs.sim_node << "\n";
  out << "  base      ";
  for (const SettingLine& b : c.base) out << " " << b.name << "=" << b.value;
  out << "\n  summary   ";
  for (const std::string& q : c.summary) out << " " << q;
  out << "\n\n  id    domain";
  for (const std::string& p : plan.parameter_names) out << "  " << p;
  out << "\n";
  for (const PlannedRun& r : plan.runs) {
    char head[32];
    std::snprintf(head, sizeof head, "  %04d  %-6d", r.id, r.domain_id);
    out << head;
    for (const NamedValue& p : r.parameters) out << "  " << p.second;
    out << "\n";
    if (!r.invalid_reason.empty()) out << "        REFUSED: " << r.invalid_reason << "\n";
  }
  if (!plan.runs.empty())
    out << "\nrun 0000 alone:\n  " << run_command_text(plan, plan.runs[0]) << "\n";
  return out.str();
}

}  // namespace ves::campaign
