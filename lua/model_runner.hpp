// The model runner of VESVISION-v3: loads a Lua model script, runs it, then steps the bodies
// engine every dt (vesPeriodicTask before each integration) until tmax, with built-in output,
// keypress delivery, dump/restore, clean ends on SIGINT/SIGTERM and blow-up handling.
// `sim_node --model FILE.lua ...` calls run_model_main(); its options are in model_usage() and
// docs/lua_api.md.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/key_bindings.hpp"
#include "vesvision_lua.hpp"

struct lua_State;

namespace ves::io {
class TimeSeriesWriter;
}

namespace ves::lua {

struct RunOptions {
  std::string model_path;                   // the script
  std::optional<double> tmax_s;             // --tmax: overrides the script's vesSetParams tmax
  std::string output_path;                  // --output: built-in time series ("" = none)
  std::string output_format;                // csv | netcdf | both; "" = from the file extension
  std::vector<std::string> output_bodies;   // --output-bodies: global names or ids; empty = all
  std::vector<std::string> output_forces;   // --output-forces: global names (tension columns)
  std::optional<double> output_interval_s;  // --output-interval; default: dt
  std::string restore_path;                 // --restore: vesRestoreState after the script ran
  std::string dump_path;                    // --dump: state at the end (also after a signal)
  std::string blowup_dump_path;             // --blowup-dump; default MODEL_blowup.nc
  // --key T:K: key K (one character, or a key name of io/key_bindings.hpp such as "Esc",
  // "Left") delivered at the first tick >= T.
  std::vector<std::pair<double, std::string>> keys;
  bool quiet = false;  // --quiet: no progress/summary lines
};

// Exit statuses of run() / run_model_main().
enum RunStatus : int {
  kRunOk = 0,
  kRunScriptError = 1,  // syntax/runtime error of the script, bad option values
  kRunUsageError = 2,   // bad command line
  kRunBlowUp = 3,       // NaN / step size underflow; the last good state was dumped
  // 128 + signal number after SIGINT / SIGTERM
};

class ModelRunner {
 public:
  explicit ModelRunner(std::ostream& log);
  ~ModelRunner();
  ModelRunner(const ModelRunner&) = delete;
  ModelRunner& operator=(const ModelRunner&) = delete;

  // Runs a script's main chunk (it defines the model). Throws ScriptError
  // ("FILE:LINE: message" + traceback) on a syntax or runtime error.
  void load_file(const std::string& path);
  void load_string(const std::string& code, const std::string& chunk_name);

  // Seed Table 4: calls the script's vesKeypressHandler(key, t) if defined and returns its
  // boolean (true: the script used the key); false if there is none. ScriptError on a Lua error
  // or a non-boolean result. `key` is one character or a key name of io/key_bindings.hpp; the
  // script gets a one-length string for characters and for "Esc" (ASCII 27), the name for the
  // other special keys ("Left", "PageUp", ...).
  bool keypress(const std::string& key, double t);
  bool keypress(char key, double t) { return keypress(std::string(1, key), t); }
  // keypress(), then, if the script did not use the key, its default meaning from the one key
  // table (io/key_bindings.hpp): a kSim key changes user_requests() (the requests a flight
  // algorithm would read; a Lua model has none, so they are only recorded and logged); a
  // kViewer key (q/Esc close the viewer, view keys) means nothing to the simulation, which goes
  // on. Returns whether anything used the key. A run ends at tmax or on SIGINT/SIGTERM only.
  bool handle_key(const std::string& key);
  bool handle_key(char key) { return handle_key(std::string(1, key)); }
  const io::UserRequestState& user_requests() const { return user_requests_; }

  // The whole run (load, optional restore, loop, output, final dump); prints errors to the log
  // and returns a RunStatus (or 128 + signal).
  int run(const RunOptions& options);

  // Stepping for hosts and tests: one engine step, or steps until time() >= t_end_s.
  void step();
  void run_until(double t_end_s);

  void dump_state(const std::string& path) const;
  void restore_state(const std::string& path);

  // A host's per-tick hook (sim_node's pacing and DDS wrapper, sim_node/app/lua_session.hpp):
  // run() calls it at every tick, after the --key keys and the output record of that tick and
  // before the end test and the step, so at t = start, start + dt, ..., and at tmax. It may
  // sleep (pacing), call handle_key() and read engine()/context(). Its exceptions end the run
  // like a script error (status kRunScriptError); request_stop() ends it cleanly. While it
  // sleeps it should watch pending_signal() so SIGINT/SIGTERM end the run at once.
  using TickHook = std::function<void(ModelRunner& runner)>;
  void set_tick_hook(TickHook hook) { tick_hook_ = std::move(hook); }
  // The SIGINT/SIGTERM number received during run(), 0 if none.
  static int pending_signal();

  void request_stop() { stop_requested_ = true; }
  bool stop_requested() const { return stop_requested_; }

  BodiesEngine& engine() { return context_->engine; }
  ModelContext& context() { return *context_; }
  lua_State* lua() { return L_; }
  // Closes the Lua state (its open files are flushed and closed). Idempotent.
  void close();

 private:
  std::ostream& log_;
  std::unique_ptr<ModelContext> context_;
  lua_State* L_ = nullptr;
  bool stop_requested_ = false;
  TickHook tick_hook_;
  io::UserRequestState user_requests_;
};

// The command-line options (also printed by --help).
std::string model_usage(const char* program);
// Parses argv (everything after the program name; "--model" may be omitted before FILE).
// Returns false and fills *error on bad input.
bool parse_run_options(int argc, char** argv, RunOptions* options, std::string* error);
// `sim_node --model FILE.lua [options]`: parses, runs, returns the exit status.
int run_model_main(int argc, char** argv);

}  // namespace ves::lua
