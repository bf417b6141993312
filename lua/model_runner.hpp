// The Lua side of a VESVISION-v3 model: a Lua state with the vesvision bindings, the script's
// model, keypress delivery (vesKeypressHandler, then the key table), dump/restore and the
// built-in body output. The run itself (stepping every dt, pacing, events, checkpoints) is
// sim_node's run layer (sim_node/app/bodies_simulation.hpp, pacer.hpp).
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/key_bindings.hpp"
#include "io/timeseries_writer.hpp"
#include "vesvision_lua.hpp"

struct lua_State;

namespace ves::lua {

// What the built-in time series of a Lua model holds (options output, output_format,
// output_bodies, output_forces, dt_output of sim_node).
struct BodyOutputOptions {
  std::string model_path;                   // for the file's title
  std::string output_path;                  // FILE.csv -> CSV, FILE.nc -> netCDF, else both
  std::string output_format;                // csv | netcdf | both; "" = from the file extension
  std::vector<std::string> output_bodies;   // global names or ids; empty = all
  std::vector<std::string> output_forces;   // global names (tension columns)
  std::optional<double> output_interval_s;  // default: the model's dt
  int flush_every = 1;                      // records between flushes
  std::optional<io::TimeSeriesResume> resume;  // continue the files of a checkpointed run
};

// The built-in output: chosen bodies' state and chosen forces' tension at an interval.
struct BodyOutput {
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
  void record(const BodiesEngine& engine);
};
// Resolves the names in the script's globals (std::invalid_argument naming a bad one).
std::unique_ptr<BodyOutput> make_body_output(lua_State* L, BodiesEngine& engine,
                                             const BodyOutputOptions& options);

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
  io::UserRequestState& mutable_user_requests() { return user_requests_; }

  // Stepping for hosts and tests: one engine step, or steps until time() >= t_end_s.
  void step();
  void run_until(double t_end_s);

  void dump_state(const std::string& path) const;
  void restore_state(const std::string& path);

  // Async-signal-safe: makes Lua code that is running now (or the next Lua call) raise the
  // error "interrupted by a signal", so a script busy in a loop gives up (as lua.c does).
  static void interrupt_async();

  BodiesEngine& engine() { return context_->engine; }
  ModelContext& context() { return *context_; }
  lua_State* lua() { return L_; }
  // Closes the Lua state (its open files are flushed and closed). Idempotent.
  void close();

 private:
  std::ostream& log_;
  std::unique_ptr<ModelContext> context_;
  lua_State* L_ = nullptr;
  io::UserRequestState user_requests_;
};

}  // namespace ves::lua
