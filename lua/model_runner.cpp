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
#include "physics/common/number_text.hpp"

namespace ves::lua {

namespace {

// --- interrupting a script busy in Lua code ------------------------------------------------

lua_State* volatile g_active_lua = nullptr;

void stop_hook(lua_State* L, lua_Debug*) {
  lua_sethook(L, nullptr, 0, 0);
  luaL_error(L, "interrupted by a signal");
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

}  // namespace

void BodyOutput::record(const BodiesEngine& engine) {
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

std::unique_ptr<BodyOutput> make_body_output(lua_State* L, BodiesEngine& engine,
                                             const BodyOutputOptions& o) {
  auto out = std::make_unique<BodyOutput>();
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
        throw std::invalid_argument("option output_bodies: there is no body with id " + name);
      bodies.emplace_back("body" + name, h);
      continue;
    }
    push_global_path(L, name);
    const bool ok = is_body_handle(L, -1, &h);
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    if (!ok)
      throw std::invalid_argument("option output_bodies: '" + name +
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
      throw std::invalid_argument("option output_forces: '" + name +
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
  wo.resume = o.resume;
  wo.flush_every = o.flush_every;
  out->writer = std::make_unique<io::TimeSeriesWriter>(wo, columns);
  for (const auto& [label, h] : bodies) {
    BodyOutput::BodyColumns b;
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
    throw std::invalid_argument("output interval (dt_output) = " +
                                significant_digits_text(out->interval_s, 17) + " must be positive");
  out->next_time_s = engine.time();
  return out;
}

ModelRunner::ModelRunner(std::ostream& log)
    : log_(log), context_(std::make_unique<ModelContext>()) {
  L_ = luaL_newstate();
  if (!L_) throw std::runtime_error("ModelRunner: cannot create a Lua state (out of memory)");
  luaL_openlibs(L_);
  g_active_lua = L_;
  context_->warn = [this](const std::string& m) { log_ << "vesvision: warning: " << m << "\n"; };
  open_vesvision(L_, context_.get());
}

ModelRunner::~ModelRunner() {
  close();
}

void ModelRunner::close() {
  if (L_) {
    context_->engine.set_periodic_task({});
    if (g_active_lua == L_) g_active_lua = nullptr;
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
  log_ << "vesvision: key '" << name << "' at t = " << significant_digits_text(engine().time(), 17)
       << " s: " << b->description
       << " (recorded; a bodies-engine model has no flight algorithm to read it)\n";
  return true;
}

void ModelRunner::interrupt_async() {
  // As lua.c does: a hook is the one thing that may be set from a signal handler.
  if (g_active_lua)
    lua_sethook(g_active_lua, stop_hook, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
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

}  // namespace ves::lua
