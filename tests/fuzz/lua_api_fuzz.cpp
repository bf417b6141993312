// libFuzzer harness: the Lua API of the bodies engine (lua/vesvision_lua.*, docs/lua_api.md),
// structure-aware. The fuzzer's bytes choose a script from a grammar of API calls with hostile
// arguments (NaN, infinities, huge and negative numbers, wrong types, vectors of the wrong
// length, unknown and misspelled property names, handles of the wrong kind, tables whose
// metamethods raise errors, dump/restore of missing or foreign files); the script then runs as
// sim_node runs a model: main chunk, a few engine steps (vesPeriodicTask), a key press.
// Most calls are wrapped in pcall so that later calls still run; the others raise.
// Property: the only error that reaches C++ is ScriptError, and it names the script.
// VES_FUZZ_PRINT=1 prints each generated script (to read a crash input: run the harness on it).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "fuzz_util.hpp"
#include "model_runner.hpp"
#include "physics/bodies/model_error.hpp"
#include "vesvision_lua.hpp"

namespace {

using ves::fuzz::ByteReader;

constexpr const char* kChunk = "fuzz_model.lua";

const char* const kNumbers[] = {
    "0",     "1",      "-1",   "0.5",  "3",      "1e308",           "-1e308",          "(0/0)",
    "(1/0)", "(-1/0)", "2^53", "-0.0", "1e-320", "math.maxinteger", "math.mininteger", "10",
    "1e-9",  "600"};
const char* const kStrings[] = {
    "\"\"",     "\"box\"",   "\"cylinder\"",          "\"pointmass\"",    "\"\\0\"",
    "\"mass\"", "\"heavy\"", "string.rep('x', 5000)", "\"rotataeaxis2\"", "\"d\"",
    "\"Esc\""};
const char* const kBodyProps[] = {
    "mass",   "radius",      "height",     "boxsize",      "rCM",         "v",
    "omega",  "rotateangle", "rotateaxis", "rotateangle2", "rotateaxis2", "rotataeaxis2",
    "colour", "mas",         "x",          "qs",           "Lx",          "vz"};
const char* const kForceProps[] = {"springconst",
                                   "r0",
                                   "r0dot",
                                   "rel_lossmodulus",
                                   "dampconst",
                                   "longest_rateindependent_period",
                                   "shortest_rateindependent_period",
                                   "spring"};
const char* const kParams[] = {
    "eps_rel",  "eps_abs", "dt", "tmax", "rcamera", "gxx", "gyy", "gzz", "solarwind_startepoch",
    "planetGM", "dtt"};
const char* const kBodyVars[] = {"b0", "b1", "b2", "b3"};
const char* const kForceVars[] = {"f0", "f1", "f2"};

// The vector-valued properties (the others are numbers).
bool is_vector_property(const std::string& name) {
  static const char* const kVectors[] = {
      "boxsize", "rCM", "v", "omega", "rotateaxis", "rotateaxis2", "rotataeaxis2", "colour"};
  for (const char* v : kVectors)
    if (name == v) return true;
  return false;
}

template <std::size_t N>
const char* pick(ByteReader& in, const char* const (&list)[N]) {
  return list[in.pick(N)];
}

class ScriptGenerator {
 public:
  explicit ScriptGenerator(ByteReader& in) : in_(in) {}

  std::string script() {
    out_ << "local DUMP = os.getenv('VES_FUZZ_DUMP')\n";
    out_ << "local hostile = setmetatable({}, {__index = function() error('hostile __index') end,"
            " __len = function() error('hostile __len') end})\n";
    const unsigned n = 1 + in_.pick(24);
    for (unsigned i = 0; i < n && !in_.empty(); ++i) statement(0);
    if (in_.pick(2)) {
      out_ << "function vesPeriodicTask(t)\n";
      const unsigned m = in_.pick(6);
      for (unsigned i = 0; i < m; ++i) statement(1);
      out_ << "end\n";
    }
    if (in_.pick(2)) out_ << "function vesKeypressHandler(key, t) return " << value(1) << " end\n";
    return out_.str();
  }

 private:
  // A value of any kind (depth limits nesting).
  std::string value(int depth) {
    switch (in_.pick(depth > 1 ? 6 : 9)) {
      case 0:
        return pick(in_, kNumbers);
      case 1:
        return pick(in_, kStrings);
      case 2:
        return "nil";
      case 3:
        return in_.pick(2) ? "true" : "false";
      case 4:
        return pick(in_, kBodyVars);
      case 5:
        return pick(in_, kForceVars);
      case 6:
        return vector(depth + 1);
      case 7:
        return in_.pick(2) ? "hostile" : "function() return 1 end";
      default:
        return properties(kBodyProps, depth + 1);
    }
  }
  std::string number() { return in_.pick(8) ? pick(in_, kNumbers) : value(1); }
  // Mostly three numbers, sometimes the wrong count or kind, or a Vector.
  std::string vector(int depth) {
    const unsigned k = in_.pick(8);
    if (k == 0) return value(depth + 1);
    const unsigned count = k == 1 ? in_.pick(6) : 3;
    std::string s = (k == 2 ? "Vector.new({" : "{");
    for (unsigned i = 0; i < count; ++i) s += (i ? ", " : "") + number();
    return s + (k == 2 ? "})" : "}");
  }
  template <std::size_t N>
  std::string properties(const char* const (&names)[N], int depth) {
    if (in_.pick(10) == 0) return value(depth + 1);
    // Bodies mostly get a mass, so that most scripts build a model that steps.
    std::string s = names == kBodyProps && in_.pick(4) ? "{mass = " + number() + ", " : "{";
    const unsigned count = in_.pick(6);
    for (unsigned i = 0; i < count; ++i) {
      if (in_.pick(12) == 0) {
        s += "[1] = " + value(depth + 1) + ", ";  // a key that is not a name
        continue;
      }
      const std::string name = pick(in_, names);
      s += name + " = " + (is_vector_property(name) && in_.pick(8) ? vector(depth + 1) : number()) +
           ", ";
    }
    return s + "}";
  }
  std::string body() { return in_.pick(6) ? pick(in_, kBodyVars) : value(2); }
  std::string force() { return in_.pick(6) ? pick(in_, kForceVars) : value(2); }
  std::string file() {
    switch (in_.pick(4)) {
      case 0:
        return "\"/nonexistent/dir/state.nc\"";
      case 1:
        return value(2);
      default:
        return "DUMP";
    }
  }

  // One API call as an expression.
  std::string call() {
    switch (in_.pick(22)) {
      case 0:
        return "vesSetParams(" + properties(kParams, 1) + ")";
      case 1:
      case 2: {
        const unsigned t = in_.pick(5);
        const std::string type = t < 3 ? kStrings[1 + t] : value(2);
        return "vesCreateBody(" + type + ", " + properties(kBodyProps, 1) + ")";
      }
      case 3:
        return "vesGetBodyData(" + body() + ")";
      case 4:
        return "vesRedefineBodyData(" + body() + ", " +
               (in_.pick(2) ? "vesGetBodyData(" + body() + ")" : properties(kBodyProps, 1)) + ")";
      case 5:
      case 6:
        return "vesDefineInteractionForce(" + body() + ", " + body() + ", " + vector(1) + ", " +
               vector(1) + (in_.pick(4) ? ", " + properties(kForceProps, 1) : "") + ")";
      case 7:
        return "vesRedefineInteractionForce(" + force() + ", " + properties(kForceProps, 1) + ")";
      case 8:
        return "vesGetForceValue(" + force() + ")";
      case 9:
        return "vesGetForceParams(" + force() + ")";
      case 10:
        return "vesSetExternalForce(" + body() + ", " + vector(1) + ")";
      case 11:
        return "vesAddExternalForce(" + body() + ", " + vector(1) + ")";
      case 12:
        return "vesGetDeltav()";
      case 13:
        return "vesSetInfoString(" + value(1) + ")";
      case 14:
        return "vesSetWindowTitle(" + value(1) + ")";
      case 15:
        return "vesGetSolarWind(" + number() + ")";
      case 16:
        return "vesGetParams()";
      case 17:
        return "vesGetTime()";
      case 18:
        return "vesDumpState(" + file() + ")";
      case 19:
        return "vesRestoreState(" + file() + ")";
      case 20:
        return "Normalise(" + vector(1) + ")";
      default:
        return "CrossProduct(" + vector(1) + ", " + vector(1) + ")";
    }
  }

  // An assignment of a call's result to a handle variable, or a bare call; mostly in pcall.
  void statement(int indent) {
    const std::string pad(2 * static_cast<std::size_t>(indent), ' ');
    std::string c = call();
    const bool protect = in_.pick(8) != 0;
    std::string target;
    if (c.rfind("vesCreateBody", 0) == 0) target = pick(in_, kBodyVars);
    if (c.rfind("vesDefineInteractionForce", 0) == 0) target = pick(in_, kForceVars);
    if (protect) {
      // pcall(f, args): the function and its arguments split at the first '('.
      const std::size_t open = c.find('(');
      const std::string args = c.substr(open + 1, c.size() - open - 2);
      c = "select(2, pcall(" + c.substr(0, open) + (args.empty() ? "" : ", " + args) + "))";
    }
    out_ << pad << (target.empty() ? "local _ = " : target + " = ") << c << "\n";
  }

  ByteReader& in_;
  std::ostringstream out_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Scripts dump to DUMP, and to whatever a hostile argument names (vesDumpState(1e308) writes
  // "1e+308"): the harness works in a scratch folder of its own, so that lands there.
  static const std::string dump = [] {
    const std::filesystem::path dir = ves::fuzz::temp_path("lua_cwd");
    std::filesystem::create_directories(dir);
    std::filesystem::current_path(dir);
    const std::string path = (dir / "lua_dump.nc").string();
    ::setenv("VES_FUZZ_DUMP", path.c_str(), 1);
    return path;
  }();
  static const bool print = std::getenv("VES_FUZZ_PRINT") != nullptr;
  ByteReader in(data, size);
  const std::string script = ScriptGenerator(in).script();
  if (print) std::fprintf(stderr, "--- script\n%s---\n", script.c_str());
  std::ostringstream log;
  ves::lua::ModelRunner runner(log);
  runner.context().warn = [](const std::string&) {};
  try {
    runner.load_string(script, kChunk);
    for (int i = 0; i < 3; ++i) runner.step();
    (void)runner.keypress("d", 0.0);
  } catch (const ves::lua::ScriptError& e) {
    ves::fuzz::require_mentions(e.what(), kChunk);
  } catch (const ves::ModelError& e) {
    // step() refuses a model it cannot integrate (no bodies, dt not set, ...), naming the value.
  }
  return 0;
}
