// libFuzzer harness: the state file reader (sim_node/io/state_file.*) and the bodies engine
// state read from it (lua/engine_state_file.*, vesRestoreState / sim_node --restore), then
// restored into an engine and stepped once, as a restart does.
// Byte 0 chooses the input:
//   even: the remaining bytes are the file, as they are (a truncated, corrupt or foreign file);
//   odd:  the remaining bytes drive a structure-aware writer: every variable and attribute of an
//         engine state file with fuzzer-chosen presence, type, length and values, written with
//         StateFileWriter, so that the content checksum is valid and the reader gets past it
//         (the checksum guards against accidents, not against a hostile author).
// Property: the only errors are StateFileError naming the file, and ModelError (the engine's
// validation of a restored state).
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine_state_file.hpp"
#include "fuzz_util.hpp"
#include "io/state_file.hpp"
#include "physics/bodies/bodies_engine.hpp"
#include "physics/bodies/model_error.hpp"

namespace {

using ves::fuzz::ByteReader;

double pick_double(ByteReader& in) {
  static const double kValues[] = {0.0,
                                   1.0,
                                   -1.0,
                                   0.5,
                                   1e-300,
                                   1e300,
                                   -1e300,
                                   std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::denorm_min(),
                                   600.0};
  const unsigned k = in.pick(16);
  if (k < 12) return kValues[k];
  return static_cast<double>(static_cast<std::int8_t>(in.byte()));
}

std::int64_t pick_int64(ByteReader& in, std::int64_t n) {
  const unsigned k = in.pick(10);
  switch (k) {
    case 0:
      return 0;
    case 1:
      return 1;
    case 2:
      return -1;
    case 3:
      return n;
    case 4:
      return n + 1;
    case 5:
      return std::numeric_limits<std::int64_t>::max();
    case 6:
      return std::numeric_limits<std::int64_t>::min();
    case 7:
      return static_cast<std::int64_t>(1) << 40;
    default:
      return in.byte();
  }
}

// One variable of an engine state file: its name, type and nominal row width (0: a scalar
// string), and how many rows it nominally has ('b' bodies, 'B' bodies + 1, 'f' forces,
// 'F' forces + 1, 's' state values, 't' spectrum terms, or a fixed count).
struct VariableSpec {
  const char* name;
  char type;  // 'd' double, 'i' int64, 's' string
  char rows;  // see above, or '1'..'9'/'x' (10) fixed
  std::size_t width;
};

constexpr VariableSpec kVariables[] = {
    {"time", 'd', '1', 1},
    {"steps_done", 'i', '1', 1},
    {"delta_v", 'd', '3', 1},
    {"params", 'd', 'x', 1},
    {"next_ids", 'i', '2', 1},
    {"body.id", 'i', 'b', 1},
    {"body.type", 'i', 'b', 1},
    {"body.mass", 'd', 'b', 1},
    {"body.radius", 'd', 'b', 1},
    {"body.height", 'd', 'b', 1},
    {"body.boxsize", 'd', 'b', 3},
    {"body.colour", 'd', 'b', 3},
    {"body.external_force", 'd', 'b', 3},
    {"body.state_offset", 'i', 'B', 1},
    {"body.state", 'd', 's', 1},
    {"force.id", 'i', 'f', 1},
    {"force.body_a", 'i', 'f', 1},
    {"force.body_b", 'i', 'f', 1},
    {"force.rA", 'd', 'f', 3},
    {"force.rB", 'd', 'f', 3},
    {"force.params", 'd', 'f', 7},
    {"force.spectrum_offset", 'i', 'F', 1},
    {"force.relaxation_time", 'd', 't', 1},
    {"force.relative_stiffness", 'd', 't', 1},
    {"force.internal_state", 'd', 't', 1},
    {"integrator.real", 'd', '4', 1},
    {"integrator.int", 'i', '9', 1},
    {"integrator.k1", 'd', 's', 1},
    {"integrator.y_fsal", 'd', 's', 1},
    {"info_string", 's', '1', 0},
    {"window_title", 's', '1', 0},
};

void write_structured(const std::string& path, ByteReader& in) {
  const std::size_t bodies = in.pick(4), forces = in.pick(3), terms = in.pick(5);
  const std::size_t states = 6 * bodies + in.pick(14);
  ves::io::StateFileWriter w(path);
  if (in.pick(8) != 0) w.put_attribute("format", "vesvision bodies engine state");
  if (in.pick(8) != 0) w.put_attribute("format_version", static_cast<std::int64_t>(in.pick(3)));
  w.put_attribute("model_signature", in.string(16));
  for (const VariableSpec& v : kVariables) {
    const unsigned how = in.pick(16);
    if (how == 0) continue;  // missing
    if (v.type == 's') {
      w.put_string(v.name, in.string(32));
      continue;
    }
    std::size_t rows = 0;
    switch (v.rows) {
      case 'b':
        rows = bodies;
        break;
      case 'B':
        rows = bodies + 1;
        break;
      case 'f':
        rows = forces;
        break;
      case 'F':
        rows = forces + 1;
        break;
      case 's':
        rows = states;
        break;
      case 't':
        rows = terms;
        break;
      case 'x':
        rows = 10;
        break;
      default:
        rows = static_cast<std::size_t>(v.rows - '0');
    }
    if (how == 1) rows = in.pick(12);  // a wrong length
    std::vector<std::size_t> shape{rows};
    if (v.width > 1) shape.push_back(how == 2 ? in.pick(8) : v.width);  // a wrong width
    const std::size_t n = rows * (shape.size() > 1 ? shape[1] : 1);
    // how == 3: the other type than the reader expects.
    const bool as_double = (v.type == 'd') != (how == 3);
    if (as_double) {
      std::vector<double> values(n);
      for (double& x : values) x = pick_double(in);
      w.put_doubles(v.name, values, shape);
    } else {
      std::vector<std::int64_t> values(n);
      for (std::size_t i = 0; i < n; ++i) {
        // Offsets: mostly ascending as a writer makes them, sometimes anything.
        const bool offset = v.rows == 'B' || v.rows == 'F';
        values[i] = offset && in.pick(4) != 0
                        ? static_cast<std::int64_t>(i * (v.rows == 'B' ? 6 : 1))
                        : pick_int64(in, static_cast<std::int64_t>(rows));
      }
      w.put_int64s(v.name, values, shape);
    }
  }
  w.commit();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = ves::fuzz::temp_path("state.nc");
  if (data[0] & 1) {
    ByteReader in(data + 1, size - 1);
    try {
      write_structured(path, in);
    } catch (const ves::io::StateFileError&) {
      return 0;  // the writer refused a value (a string with a NUL): nothing to read
    }
  } else {
    ves::fuzz::write_bytes(path, data + 1, size - 1);
  }
  try {
    ves::lua::ScriptStrings strings;
    const ves::EngineState state = ves::lua::read_engine_state(path, "", &strings);
    ves::BodiesEngine engine;
    engine.restore_state(state);
    engine.step();
  } catch (const ves::io::StateFileError& e) {
    ves::fuzz::require_mentions(e.what(), path);
  } catch (const ves::ModelError&) {
    // The engine refused the restored state (its message names the call and the value).
  }
  return 0;
}
