#include "summary_table.hpp"

#include <netcdf.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "csv_fields.hpp"
#include "io/netcdf_error.hpp"
#include "physics/common/number_text.hpp"
#include "summary_quantities.hpp"

namespace ves::campaign {
namespace {

namespace fs = std::filesystem;

bool is_number_text(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return *end == '\0';
}

// Whether every run's value of parameter P is a number (then it is a double variable and
// may be plotted).
bool numeric_parameter(const Plan& plan, std::size_t p) {
  for (const PlannedRun& r : plan.runs)
    if (!is_number_text(r.parameters[p].second)) return false;
  return true;
}

std::string quantity_text(const RunState& s, std::size_t q) {
  return s.status == RunStatus::kDone ? exact_number_text(s.quantities[q]) : "";
}

void check(int status, const std::string& path, const char* call) {
  io::check_netcdf(status, call, path);
}

void write_netcdf(const Plan& plan, const std::vector<RunState>& states, const std::string& path) {
  const std::string part = path + ".part";
  int nc = 0;
  check(nc_create(part.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc), part, "nc_create");
  const std::size_t n = plan.runs.size();
  int dim = 0;
  check(nc_def_dim(nc, "run", n, &dim), part, "nc_def_dim");
  const auto text_attr = [&](int var, const char* name, const std::string& value) {
    check(nc_put_att_text(nc, var, name, value.size(), value.c_str()), part, "nc_put_att_text");
  };
  text_attr(NC_GLOBAL, "title", "vesvision campaign " + plan.campaign.name);
  text_attr(NC_GLOBAL, "source", "vescampaign");
  int id_var = 0, status_var = 0, error_var = 0, command_var = 0;
  check(nc_def_var(nc, "id", NC_INT, 1, &dim, &id_var), part, "nc_def_var");
  check(nc_def_var(nc, "status", NC_STRING, 1, &dim, &status_var), part, "nc_def_var");
  text_attr(status_var, "long_name", "done, failed, partial or pending");
  std::vector<int> param_vars, quantity_vars;
  for (std::size_t p = 0; p < plan.parameter_names.size(); ++p) {
    int v = 0;
    check(nc_def_var(nc, plan.parameter_names[p].c_str(),
                     numeric_parameter(plan, p) ? NC_DOUBLE : NC_STRING, 1, &dim, &v),
          part, "nc_def_var");
    text_attr(v, "long_name", "sim_node option " + plan.parameter_names[p]);
    param_vars.push_back(v);
  }
  for (const std::string& q : plan.campaign.summary) {
    int v = 0;
    check(nc_def_var(nc, q.c_str(), NC_DOUBLE, 1, &dim, &v), part, "nc_def_var");
    const QuantitySpec* spec = find_summary_quantity(q);
    text_attr(v, "units", spec->unit);
    text_attr(v, "long_name", spec->meaning);
    const double fill = std::nan("");
    check(nc_put_att_double(nc, v, "_FillValue", NC_DOUBLE, 1, &fill), part, "nc_put_att");
    quantity_vars.push_back(v);
  }
  check(nc_def_var(nc, "error", NC_STRING, 1, &dim, &error_var), part, "nc_def_var");
  check(nc_def_var(nc, "command", NC_STRING, 1, &dim, &command_var), part, "nc_def_var");
  text_attr(command_var, "long_name", "shell command that repeats the run on its own");
  check(nc_enddef(nc), part, "nc_enddef");

  const auto put_strings = [&](int var, const std::vector<std::string>& values) {
    std::vector<const char*> p;
    for (const std::string& s : values) p.push_back(s.c_str());
    if (!p.empty()) check(nc_put_var_string(nc, var, p.data()), part, "nc_put_var_string");
  };
  std::vector<int> ids;
  std::vector<std::string> status, errors, commands;
  for (std::size_t i = 0; i < n; ++i) {
    ids.push_back(plan.runs[i].id);
    status.push_back(run_status_name(states[i].status));
    errors.push_back(states[i].error);
    commands.push_back(run_command_text(plan, plan.runs[i]));
  }
  if (n > 0) check(nc_put_var_int(nc, id_var, ids.data()), part, "nc_put_var_int");
  put_strings(status_var, status);
  put_strings(error_var, errors);
  put_strings(command_var, commands);
  for (std::size_t p = 0; p < param_vars.size(); ++p) {
    if (numeric_parameter(plan, p)) {
      std::vector<double> v;
      for (const PlannedRun& r : plan.runs)
        v.push_back(std::strtod(r.parameters[p].second.c_str(), nullptr));
      if (n > 0) check(nc_put_var_double(nc, param_vars[p], v.data()), part, "nc_put_var_double");
    } else {
      std::vector<std::string> v;
      for (const PlannedRun& r : plan.runs) v.push_back(r.parameters[p].second);
      put_strings(param_vars[p], v);
    }
  }
  for (std::size_t q = 0; q < quantity_vars.size(); ++q) {
    std::vector<double> v;
    for (const RunState& s : states)
      v.push_back(s.status == RunStatus::kDone ? s.quantities[q] : std::nan(""));
    if (n > 0) check(nc_put_var_double(nc, quantity_vars[q], v.data()), part, "nc_put_var_double");
  }
  check(nc_close(nc), part, "nc_close");
  fs::rename(part, path);
}

}  // namespace

std::vector<RunState> read_run_states(const Plan& plan) {
  std::vector<RunState> states;
  for (const PlannedRun& r : plan.runs)
    states.push_back(read_run_state(run_folder(plan, r.id), plan.campaign.summary));
  return states;
}

std::vector<std::string> write_summary_table(const Plan& plan,
                                             const std::vector<RunState>& states) {
  const std::string dir = plan.campaign.output_dir;
  fs::create_directories(dir);
  std::ostringstream csv;
  csv << "id,status";
  for (const std::string& p : plan.parameter_names) csv << "," << csv_field(p);
  for (const std::string& q : plan.campaign.summary)
    csv << "," << csv_field(q + " [" + find_summary_quantity(q)->unit + "]");
  csv << ",error,command\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& r = plan.runs[i];
    csv << r.id << "," << run_status_name(states[i].status);
    for (const NamedValue& p : r.parameters) csv << "," << csv_field(p.second);
    for (std::size_t q = 0; q < plan.campaign.summary.size(); ++q)
      csv << "," << quantity_text(states[i], q);
    csv << "," << csv_field(states[i].error) << "," << csv_field(run_command_text(plan, r)) << "\n";
  }
  write_text_file(dir + "/summary.csv", csv.str());
  write_netcdf(plan, states, dir + "/summary.nc");
  return {dir + "/summary.csv", dir + "/summary.nc"};
}

std::string write_summary_plots(const Plan& plan, const std::vector<RunState>& states) {
  if (!plan.campaign.plots) return "plots: off (plots = false)";
  const std::string dir = plan.campaign.output_dir + "/plots";
  fs::create_directories(dir);
  std::vector<std::size_t> numeric;
  for (std::size_t p = 0; p < plan.parameter_names.size(); ++p)
    if (numeric_parameter(plan, p)) numeric.push_back(p);
  // One data line per finished run: the numeric parameters, then the quantities ("?" = none).
  std::ostringstream data;
  int rows = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (states[i].status != RunStatus::kDone) continue;
    ++rows;
    for (std::size_t p : numeric) data << plan.runs[i].parameters[p].second << " ";
    for (double v : states[i].quantities)
      data << (std::isfinite(v) ? exact_number_text(v) : "?") << " ";
    data << "\n";
  }
  if (rows == 0) return "plots: none (no finished run)";
  write_text_file(dir + "/data.txt", data.str());
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,600 noenhanced\nset datafile missing '?'\n"
        "set grid\nset key off\n";
  int plots = 0;
  for (std::size_t q = 0; q < plan.campaign.summary.size(); ++q) {
    bool any_value = false;  // gnuplot stops at a plot without a single point
    for (const RunState& s : states)
      any_value = any_value || (s.status == RunStatus::kDone && std::isfinite(s.quantities[q]));
    if (!any_value) continue;
    const std::string& name = plan.campaign.summary[q];
    const std::string unit = find_summary_quantity(name)->unit;
    const int col = int(numeric.size() + q + 1);
    // Histogram: 10 bins over the values' range (one bin when all are equal).
    gp << "stats '" << dir << "/data.txt' using " << col << " nooutput\n"
       << "if (exists('STATS_records') && STATS_records > 0) {\n"
       << "  w = (STATS_max > STATS_min) ? (STATS_max - STATS_min) / 10.0 : 1.0\n"
       << "  set output '" << dir << "/hist_" << name << ".png'\n"
       << "  set title '" << plan.campaign.name << ": " << name << " (" << rows << " runs)'\n"
       << "  set xlabel '" << name << " [" << unit << "]'\n  set ylabel 'runs'\n"
       << "  set boxwidth w * 0.9\n  set style fill solid 0.5\n"
       << "  plot '" << dir << "/data.txt' using (w * floor((column(" << col
       << ") - STATS_min) / w) + STATS_min + w / 2):(1) smooth frequency with boxes\n}\n";
    ++plots;
    for (std::size_t k = 0; k < numeric.size(); ++k) {
      const std::string& param = plan.parameter_names[numeric[k]];
      gp << "set output '" << dir << "/scatter_" << name << "_vs_" << param << ".png'\n"
         << "set title '" << plan.campaign.name << ": " << name << " against " << param << "'\n"
         << "set xlabel '" << param << "'\nset ylabel '" << name << " [" << unit << "]'\n"
         << "plot '" << dir << "/data.txt' using " << k + 1 << ":" << col
         << " with points pointtype 7 pointsize 1.5\n";
      ++plots;
    }
  }
  write_text_file(dir + "/plots.gp", gp.str());
  const std::string command = "gnuplot '" + dir + "/plots.gp' > '" + dir + "/gnuplot.log' 2>&1";
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    return "plots: gnuplot not found (install gnuplot-nox); script left in " + dir + "/plots.gp";
  if (std::system(command.c_str()) != 0)
    return "plots: gnuplot failed, see " + dir + "/gnuplot.log";
  return "plots: " + std::to_string(plots) + " PNG files in " + dir;
}

}  // namespace ves::campaign
