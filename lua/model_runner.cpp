#include "model_runner.hpp"

#include <lua.hpp>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

#include "engine_state_file.hpp"
#include "io/timeseries_writer.hpp"
#include "physics/bodies/model_error.hpp"

namespace ves::lua {

namespace {

// --- signals: a flag, and a Lua hook that stops a script busy in Lua code -------------------

volatile std::sig_atomic_t g_signal = 0;
lua_State* volatile g_active_lua = nullptr;

void stop_hook(lua_State* L, lua_Debug*) {
  lua_sethook(L, nullptr, 0, 0);
  luaL_error(L, "interrupted by a signal");
}

extern "C" void on_signal(int signo) {
  g_signal = signo;
  // As lua.c does: a hook is the one thing that may be set from a signal handler.
  if (g_active_lua)
    lua_sethook(g_active_lua, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

class SignalGuard {
 public:
  explicit SignalGuard(lua_State* L) {
    g_signal = 0;
    g_active_lua = L;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    g_active_lua = nullptr;
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

const char* signal_name(int signo) {
  return signo == SIGINT ? "SIGINT" : signo == SIGTERM ? "SIGTERM" : "a signal";
}

std::string stem_of(const std::string& path) {
  std::string base =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const std::size_t dot = base.rfind('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base.empty() ? "model" : base;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Looks up a dotted global path ("tether.force") and leaves the value on the stack.
void push_global_path(lua_State* L, const std::string& path) {
  lua_pushglobaltable(L);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (lua_type(L, -1) != LUA_TTABLE) {
      lua_pop(L, 1);
      lua_pushnil(L);
      return;
    }
    lua_pushlstring(L, part.data(), part.size());
    lua_rawget(L, -2);
    lua_remove(L, -2);
    if (dot == std::string::npos) return;
    start = dot + 1;
  }
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string column_name(const std::string& label) {
  std::string n;
  for (char c : label) n += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) n = "b" + n;
  return n;
}

// The built-in output: chosen bodies' state and chosen forces' tension at an interval.
struct BuiltInOutput {
  struct BodyColumns {
    BodyHandle body;
    bool rigid = false;
    std::size_t r = 0, v = 0, q = 0, L = 0;
  };
  struct ForceColumn {
    ForceHandle force;
    std::size_t column = 0;
  };
  std::unique_ptr<io::TimeSeriesWriter> writer;
  std::vector<BodyColumns> bodies;
  std::vector<ForceColumn> forces;
  double interval_s = 0.0;
  double next_time_s = 0.0;

  void record(const BodiesEngine& engine) {
    for (const BodyColumns& b : bodies) {
      const BodyData d = engine.body_data(b.body);
      writer->set(b.r, d.r_m.data(), 3);
      writer->set(b.v, d.v_m_s.data(), 3);
      if (b.rigid) {
        const double q[4] = {d.qs, d.qx, d.qy, d.qz};
        writer->set(b.q, q, 4);
        writer->set(b.L, d.L_Nms.data(), 3);
      }
    }
    for (const ForceColumn& f : forces) writer->set(f.column, engine.force_value(f.force));
    writer->write_record(engine.time());
  }
};

std::unique_ptr<BuiltInOutput> make_output(lua_State* L, BodiesEngine& engine,
                                           const RunOptions& o) {
  auto out = std::make_unique<BuiltInOutput>();
  std::vector<io::TimeSeriesColumn> columns;
  std::vector<std::pair<std::string, BodyHandle>> bodies;
  if (o.output_bodies.empty()) {
    for (const BodyHandle& h : engine.model().body_handles())
      bodies.emplace_back("body" + std::to_string(h.id), h);
  }
  for (const std::string& name : o.output_bodies) {
    BodyHandle h;
    if (all_digits(name)) {
      h.id = std::strtoull(name.c_str(), nullptr, 10);
      if (!engine.model().is_alive(h))
        throw std::invalid_argument("--output-bodies: there is no body with id " + name);
      bodies.emplace_back("body" + name, h);
      continue;
    }
    push_global_path(L, name);
    const bool ok = is_body_handle(L, -1, &h);
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    if (!ok)
      throw std::invalid_argument("--output-bodies: '" + name +
                                  "' is not a body handle in the script's globals (it is " + got +
                                  ")");
    bodies.emplace_back(name, h);
  }
  std::vector<std::pair<std::string, ForceHandle>> forces;
  for (const std::string& name : o.output_forces) {
    ForceHandle h;
    push_global_path(L, name);
    const bool ok = is_force_handle(L, -1, &h);
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    if (!ok)
      throw std::invalid_argument("--output-forces: '" + name +
                                  "' is not a force handle in the script's globals (it is " + got +
                                  ")");
    forces.emplace_back(name, h);
  }
  for (const auto& [label, h] : bodies) {
    const std::string c = column_name(label);
    const bool rigid = engine.body_data(h).type != BodyType::kPointMass;
    columns.push_back({c + "_r", "m", label + " centre of mass position", 3, "xyz"});
    columns.push_back({c + "_v", "m/s", label + " centre of mass velocity", 3, "xyz"});
    if (rigid) {
      columns.push_back({c + "_q", "1", label + " attitude quaternion (s x y z)", 4, "quaternion"});
      columns.push_back({c + "_L", "N m s", label + " angular momentum", 3, "xyz"});
    }
  }
  for (const auto& [label, h] : forces)
    columns.push_back({column_name(label) + "_tension", "N", label + " tension", 0, "tether"});

  io::TimeSeriesOptions wo;
  std::string base = o.output_path;
  io::OutputFormat format = io::OutputFormat::kBoth;
  if (!o.output_format.empty()) {
    format = io::parse_output_format(o.output_format);
  } else if (ends_with(base, ".csv")) {
    format = io::OutputFormat::kCsv;
  } else if (ends_with(base, ".nc")) {
    format = io::OutputFormat::kNetcdf;
  }
  if (ends_with(base, ".csv") || ends_with(base, ".nc")) base.resize(base.rfind('.'));
  wo.base_path = base;
  wo.format = format;
  wo.title = "vesvision bodies engine output of " + o.model_path;
  out->writer = std::make_unique<io::TimeSeriesWriter>(wo, columns);
  for (const auto& [label, h] : bodies) {
    BuiltInOutput::BodyColumns b;
    b.body = h;
    const std::string c = column_name(label);
    b.rigid = engine.body_data(h).type != BodyType::kPointMass;
    b.r = out->writer->column(c + "_r");
    b.v = out->writer->column(c + "_v");
    if (b.rigid) {
      b.q = out->writer->column(c + "_q");
      b.L = out->writer->column(c + "_L");
    }
    out->bodies.push_back(b);
  }
  for (const auto& [label, h] : forces)
    out->forces.push_back({h, out->writer->column(column_name(label) + "_tension")});
  out->interval_s = o.output_interval_s.value_or(engine.params().dt_s);
  if (!(out->interval_s > 0.0) || !std::isfinite(out->interval_s))
    throw std::invalid_argument("--output-interval = " + number_text(out->interval_s) +
                                " must be positive");
  out->next_time_s = engine.time();
  return out;
}

}  // namespace

ModelRunner::ModelRunner(std::ostream& log)
    : log_(log), context_(std::make_unique<ModelContext>()) {
  L_ = luaL_newstate();
  if (!L_) throw std::runtime_error("ModelRunner: cannot create a Lua state (out of memory)");
  luaL_openlibs(L_);
  context_->warn = [this](const std::string& m) { log_ << "vesvision: warning: " << m << "\n"; };
  open_vesvision(L_, context_.get());
}

ModelRunner::~ModelRunner() {
  close();
}

void ModelRunner::close() {
  if (L_) {
    context_->engine.set_periodic_task({});
    lua_close(L_);
    L_ = nullptr;
  }
}

void ModelRunner::load_file(const std::string& path) {
  if (!L_) throw ScriptError("load_file: the Lua state is closed");
  context_->model_source = path;
  // The script's folder first on package.path, so it can require its own modules.
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  lua_getglobal(L_, "package");
  lua_getfield(L_, -1, "path");
  const std::string old_path = lua_tostring(L_, -1) ? lua_tostring(L_, -1) : "";
  lua_pop(L_, 1);
  const std::string new_path = dir + "/?.lua;" + old_path;
  lua_pushstring(L_, new_path.c_str());
  lua_setfield(L_, -2, "path");
  lua_pop(L_, 1);
  if (luaL_loadfilex(L_, path.c_str(), "t") != LUA_OK) {
    std::string message = lua_tostring(L_, -1);
    lua_pop(L_, 1);
    throw ScriptError(message);
  }
  protected_call(L_, 0, 0);
}

void ModelRunner::load_string(const std::string& code, const std::string& chunk_name) {
  if (!L_) throw ScriptError("load_string: the Lua state is closed");
  if (context_->model_source.empty()) context_->model_source = chunk_name;
  if (luaL_loadbufferx(L_, code.data(), code.size(), ("@" + chunk_name).c_str(), "t") != LUA_OK) {
    std::string message = lua_tostring(L_, -1);
    lua_pop(L_, 1);
    throw ScriptError(message);
  }
  protected_call(L_, 0, 0);
}

namespace {
// The table's name of a key ("Esc" for ASCII 27); other keys are their own name.
std::string table_key(const std::string& key) {
  return key == "\x1b" ? std::string("Esc") : key;
}
// What the script's vesKeypressHandler gets: a one-length string for characters and Esc.
std::string script_key(const std::string& key) {
  return key == "Esc" ? std::string("\x1b") : key;
}
}  // namespace

bool ModelRunner::keypress(const std::string& key_name, double t) {
  if (!L_) return false;
  const int type = lua_getglobal(L_, "vesKeypressHandler");
  if (type == LUA_TNIL) {
    lua_pop(L_, 1);
    return false;
  }
  if (type != LUA_TFUNCTION) {
    const std::string got = luaL_typename(L_, -1);
    lua_pop(L_, 1);
    throw ScriptError("vesKeypressHandler is a " + got + ", not a function");
  }
  const std::string key = script_key(key_name);
  lua_pushlstring(L_, key.data(), key.size());
  lua_pushnumber(L_, t);
  protected_call(L_, 2, 1);
  if (!lua_isboolean(L_, -1)) {
    const std::string got = luaL_typename(L_, -1);
    lua_pop(L_, 1);
    throw ScriptError("vesKeypressHandler must return a boolean (true if it used the key), got " +
                      got);
  }
  const bool used = lua_toboolean(L_, -1) != 0;
  lua_pop(L_, 1);
  return used;
}

bool ModelRunner::handle_key(const std::string& key) {
  if (keypress(key, engine().time())) return true;
  // The default meaning, from the one key table shared with the viewer and event scripts.
  const std::string name = table_key(key);
  const io::KeyBinding* b = io::apply_key(name, user_requests_);
  if (b == nullptr) return false;  // unbound, or a viewer key (q/Esc: the viewer closes)
  log_ << "vesvision: key '" << name << "' at t = " << number_text(engine().time())
       << " s: " << b->description
       << " (recorded; a bodies-engine model has no flight algorithm to read it)\n";
  return true;
}

int ModelRunner::pending_signal() {
  return g_signal;
}

void ModelRunner::step() {
  engine().step();
}

void ModelRunner::run_until(double t_end_s) {
  engine().run_until(t_end_s);
}

void ModelRunner::dump_state(const std::string& path) const {
  write_engine_state(path, context_->engine.state(),
                     {context_->info_string, context_->window_title}, context_->model_source);
}

void ModelRunner::restore_state(const std::string& path) {
  ScriptStrings strings;
  const EngineState s =
      read_engine_state(path, model_signature(context_->engine.state().model), &strings);
  context_->engine.restore_state(s);
  context_->info_string = strings.info_string;
  context_->window_title = strings.window_title;
}

int ModelRunner::run(const RunOptions& o) {
  SignalGuard guard(L_);
  BodiesEngine& eng = engine();
  std::unique_ptr<BuiltInOutput> output;
  auto interrupted = [&]() -> int {
    const int signo = g_signal;
    log_ << "vesvision: " << signal_name(signo) << " received at t = " << number_text(eng.time())
         << " s; ending the run\n";
    if (output) output->writer->close();
    if (!o.dump_path.empty()) {
      dump_state(o.dump_path);
      log_ << "vesvision: state dumped to " << o.dump_path << "\n";
    }
    close();  // flushes the files the script opened
    return 128 + signo;
  };
  try {
    try {
      load_file(o.model_path);
    } catch (const ScriptError&) {
      if (g_signal) return interrupted();
      throw;
    }
    if (!o.restore_path.empty()) {
      restore_state(o.restore_path);
      if (!o.quiet)
        log_ << "vesvision: restored " << o.restore_path << " at t = " << number_text(eng.time())
             << " s\n";
    }
    if (o.tmax_s) {
      EngineParamsUpdate u;
      u.tmax = *o.tmax_s;
      eng.set_params(u);
    }
    if (!o.output_path.empty()) output = make_output(L_, eng, o);
    std::vector<std::pair<double, std::string>> keys = o.keys;
    std::size_t next_key = 0;
    std::stable_sort(keys.begin(), keys.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    while (true) {
      if (g_signal) return interrupted();
      const double t = eng.time();
      const double slack = 1e-9 * eng.params().dt_s;
      while (next_key < keys.size() && keys[next_key].first <= t + slack)
        handle_key(keys[next_key++].second);
      if (output && t >= output->next_time_s - slack) {
        output->record(eng);
        const double k = std::floor((t + slack - output->next_time_s) / output->interval_s) + 1.0;
        output->next_time_s += k * output->interval_s;
      }
      if (tick_hook_) {
        try {
          tick_hook_(*this);
        } catch (const ScriptError&) {
          if (g_signal) return interrupted();  // the stop hook fired inside vesKeypressHandler
          throw;
        }
        if (g_signal) return interrupted();
      }
      const double tmax = eng.params().tmax_s;
      if (stop_requested_ || (tmax >= 0.0 && t >= tmax - slack)) break;
      try {
        eng.step();
      } catch (const ScriptError&) {
        if (g_signal) return interrupted();
        throw;
      } catch (const ModelError& e) {
        // A blow-up: the engine kept the last good state; keep it on disk too.
        const std::string path =
            o.blowup_dump_path.empty() ? stem_of(o.model_path) + "_blowup.nc" : o.blowup_dump_path;
        log_ << "vesvision: the simulation blew up: " << e.what() << "\n";
        if (std::string(e.what()).find(" in body") == std::string::npos) {
          // The engine names a body only when a value became non-finite; for a step size
          // underflow, name the fastest body of the last good state (the likely culprit).
          double fastest = -1.0;
          BodyHandle culprit;
          for (const BodyHandle& h : eng.model().body_handles()) {
            const double speed = eng.body_data(h).v_m_s.norm();
            if (speed > fastest) {
              fastest = speed;
              culprit = h;
            }
          }
          if (fastest >= 0.0)
            log_ << "vesvision: fastest body at t = " << number_text(eng.time())
                 << " s: body handle " << culprit.id << " ("
                 << body_type_name(eng.body_data(culprit).type)
                 << "), |v| = " << number_text(fastest) << " m/s\n";
        }
        try {
          dump_state(path);
          log_ << "vesvision: the last good state (t = " << number_text(eng.time())
               << " s) is dumped to " << path << "\n";
        } catch (const std::exception& d) {
          log_ << "vesvision: could not dump the last good state: " << d.what() << "\n";
        }
        if (output) output->writer->close();
        close();
        return kRunBlowUp;
      }
    }
    if (output) output->writer->close();
    if (!o.dump_path.empty()) dump_state(o.dump_path);
    if (!o.quiet)
      log_ << "vesvision: finished at t = " << number_text(eng.time()) << " s after "
           << eng.steps_done() << " steps\n";
    close();
    return kRunOk;
  } catch (const ScriptError& e) {
    log_ << "vesvision: error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    log_ << "vesvision: error: " << e.what() << "\n";
  }
  if (output) {
    try {
      output->writer->close();
    } catch (const std::exception&) {
    }
  }
  close();
  return kRunScriptError;
}

std::string model_usage(const char* program) {
  std::string p = program ? program : "sim_node";
  return "Usage: " + p +
         " --model FILE.lua [options]\n"
         "Runs a VESVISION-v3 bodies-engine model defined by a Lua 5.4 script (docs/lua_api.md).\n"
         "  --model FILE.lua        the model script (the word --model may be omitted)\n"
         "  --tmax T                stop at T seconds (overrides the script's tmax; the seed's\n"
         "                          scripts set none: without either the run goes on until\n"
         "                          SIGINT/SIGTERM)\n"
         "  --output FILE           built-in time series of body states: FILE.csv -> CSV,\n"
         "                          FILE.nc -> netCDF-4, otherwise both FILE.csv and FILE.nc\n"
         "  --output-format F       csv | netcdf | both (overrides the extension rule)\n"
         "  --output-bodies a,b     bodies to write: global names of body handles (dotted paths\n"
         "                          such as tether.mass work) or numeric ids; default: all\n"
         "  --output-forces f,g     interaction forces whose tension [N] is written\n"
         "  --output-interval S     seconds between records (default: the script's dt)\n"
         "  --dump FILE             dump the state at the end of the run (also after a signal)\n"
         "  --restore FILE          after the script ran, restore this dump and continue\n"
         "  --blowup-dump FILE      where the last good state goes if the run blows up\n"
         "                          (default: MODEL_blowup.nc in the working directory)\n"
         "  --key T:K               deliver key K (a character, or a name: Esc, Left, ...) at\n"
         "                          the first tick at or after T seconds: vesKeypressHandler,\n"
         "                          then the key table's default (q/Esc only close a viewer:\n"
         "                          the run goes on); repeatable\n"
         "  --quiet                 no summary lines\n"
         "  --help                  this text\n"
         "Exit status: 0 done, 1 script or option error, 2 usage error, 3 blow-up,\n"
         "128+N after signal N (SIGINT 130, SIGTERM 143; the Lua state is closed first, so the\n"
         "files a script opened are flushed).\n";
}

bool parse_run_options(int argc, char** argv, RunOptions* o, std::string* error) {
  auto number = [&](const std::string& opt, const char* text, double* out) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v)) {
      *error = opt + ": '" + text + "' is not a finite number";
      return false;
    }
    *out = v;
    return true;
  };
  auto split = [](const std::string& s) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t comma = s.find(',', start);
      const std::string part =
          s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!part.empty()) parts.push_back(part);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return parts;
  };
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    auto value = [&]() -> const char* { return argv[++i]; };
    const bool takes_value = a == "--model" || a == "--tmax" || a == "--output" ||
                             a == "--output-format" || a == "--output-bodies" ||
                             a == "--output-forces" || a == "--output-interval" || a == "--dump" ||
                             a == "--restore" || a == "--blowup-dump" || a == "--key";
    if (takes_value && !has_value) {
      *error = a + " needs a value";
      return false;
    }
    double x = 0.0;
    if (a == "--model") {
      o->model_path = value();
    } else if (a == "--tmax") {
      if (!number(a, value(), &x)) return false;
      o->tmax_s = x;
    } else if (a == "--output") {
      o->output_path = value();
    } else if (a == "--output-format") {
      o->output_format = value();
      if (o->output_format != "csv" && o->output_format != "netcdf" && o->output_format != "both") {
        *error = "--output-format: '" + o->output_format + "' is not csv, netcdf or both";
        return false;
      }
    } else if (a == "--output-bodies") {
      o->output_bodies = split(value());
    } else if (a == "--output-forces") {
      o->output_forces = split(value());
    } else if (a == "--output-interval") {
      if (!number(a, value(), &x)) return false;
      if (!(x > 0.0)) {
        *error = "--output-interval: must be positive";
        return false;
      }
      o->output_interval_s = x;
    } else if (a == "--dump") {
      o->dump_path = value();
    } else if (a == "--restore") {
      o->restore_path = value();
    } else if (a == "--blowup-dump") {
      o->blowup_dump_path = value();
    } else if (a == "--key") {
      const std::string kv = value();
      const std::size_t colon = kv.rfind(':');
      const std::string key = colon == std::string::npos ? "" : kv.substr(colon + 1);
      if (key.empty() || (key.size() > 1 && io::find_key_binding(key) == nullptr)) {
        *error = "--key: '" + kv +
                 "' is not T:K (a time and one character, or a key name such as Esc or Left)";
        return false;
      }
      if (!number(a, kv.substr(0, colon).c_str(), &x)) return false;
      o->keys.emplace_back(x, key);
    } else if (a == "--quiet") {
      o->quiet = true;
    } else if (!a.empty() && a[0] != '-' && o->model_path.empty()) {
      o->model_path = a;
    } else {
      *error = "unknown option '" + a + "'";
      return false;
    }
  }
  if (o->model_path.empty()) {
    *error = "no model script given (--model FILE.lua)";
    return false;
  }
  return true;
}

int run_model_main(int argc, char** argv) {
  const char* program = argc > 0 ? argv[0] : "sim_node";
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << model_usage(program);
      return kRunOk;
    }
  RunOptions options;
  std::string error;
  if (!parse_run_options(argc - 1, argv + 1, &options, &error)) {
    std::cerr << program << ": " << error << "\n" << model_usage(program);
    return kRunUsageError;
  }
  try {
    ModelRunner runner(std::cerr);
    return runner.run(options);
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kRunScriptError;
  }
}

}  // namespace ves::lua
