// Built-in algorithm table and the dlopen loader (algorithm_registry.hpp).
#include "algorithm_registry.hpp"

#include "vesflight.h"

#include <dlfcn.h>

#include <cstddef>
#include <filesystem>
#include <stdexcept>

// The built-in copies of flight_node/algorithms/*.c are compiled with their entry points
// renamed (flight_node/CMakeLists.txt), so several can live in one program.
extern "C" {
void ves_builtin_constant_voltage_init(void);
void ves_builtin_constant_voltage_step(void);
std::size_t ves_builtin_constant_voltage_state_size(void);
int ves_builtin_constant_voltage_state_save(void* buf, std::size_t size);
int ves_builtin_constant_voltage_state_restore(const void* buf, std::size_t size);
void ves_builtin_spin_control_init(void);
void ves_builtin_spin_control_step(void);
std::size_t ves_builtin_spin_control_state_size(void);
int ves_builtin_spin_control_state_save(void* buf, std::size_t size);
int ves_builtin_spin_control_state_restore(const void* buf, std::size_t size);
void ves_builtin_reference_init(void);
void ves_builtin_reference_step(void);
std::size_t ves_builtin_reference_state_size(void);
int ves_builtin_reference_state_save(void* buf, std::size_t size);
int ves_builtin_reference_state_restore(const void* buf, std::size_t size);
}

namespace ves::flight {

namespace {

std::vector<Algorithm> builtins() {
  return {
      {"constant_voltage", &ves_builtin_constant_voltage_init, &ves_builtin_constant_voltage_step,
       &ves_builtin_constant_voltage_state_size, &ves_builtin_constant_voltage_state_save,
       &ves_builtin_constant_voltage_state_restore},
      {"spin_control", &ves_builtin_spin_control_init, &ves_builtin_spin_control_step,
       &ves_builtin_spin_control_state_size, &ves_builtin_spin_control_state_save,
       &ves_builtin_spin_control_state_restore},
      {"reference", &ves_builtin_reference_init, &ves_builtin_reference_step,
       &ves_builtin_reference_state_size, &ves_builtin_reference_state_save,
       &ves_builtin_reference_state_restore},
  };
}

// dlsym as a function pointer of type F (POSIX: a data pointer from dlsym converts to one).
template <typename F>
F symbol(void* handle, const char* name) {
  return reinterpret_cast<F>(::dlsym(handle, name));
}

bool looks_like_path(const std::string& s) {
  return s.find('/') != std::string::npos ||
         (s.size() > 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

}  // namespace

std::vector<std::string> builtin_algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : builtins()) names.push_back(a.name);
  return names;
}

Algorithm find_algorithm(const std::string& name_or_path) {
  if (!looks_like_path(name_or_path)) {
    for (const auto& a : builtins())
      if (a.name == name_or_path) return a;
    std::string known;
    for (const auto& n : builtin_algorithm_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("ves::flight::find_algorithm: no built-in algorithm '" +
                                name_or_path + "' (built in: " + known +
                                "; or give a path to a shared library)");
  }
  // A path (with '/') must name a file; a bare "libx.so" is looked up by dlopen on the library
  // search path (LD_LIBRARY_PATH, ...), and its error names it.
  std::error_code error;
  if (name_or_path.find('/') != std::string::npos &&
      !std::filesystem::is_regular_file(name_or_path, error))
    throw std::invalid_argument("ves::flight::find_algorithm: algorithm library '" + name_or_path +
                                "' does not exist (or is not a file)");
  void* handle = ::dlopen(name_or_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw std::invalid_argument("ves::flight::find_algorithm: cannot load '" + name_or_path +
                                "': " + (why != nullptr ? why : "unknown dlopen error"));
  }
  Algorithm a;
  a.name = name_or_path;
  a.step = symbol<decltype(a.step)>(handle, "flight_step");
  a.init = symbol<decltype(a.init)>(handle, "flight_init");
  a.state_size = symbol<decltype(a.state_size)>(handle, "flight_state_size");
  a.state_save = symbol<decltype(a.state_save)>(handle, "flight_state_save");
  a.state_restore = symbol<decltype(a.state_restore)>(handle, "flight_state_restore");
  if (a.step == nullptr) {
    ::dlclose(handle);
    throw std::invalid_argument("ves::flight::find_algorithm: '" + name_or_path +
                                "' does not export flight_step()");
  }
  // An algorithm that says which vesflight.h it was built against must match this one.
  if (const auto version = symbol<int (*)(void)>(handle, "flight_api_version")) {
    const int built_with = version();
    if (built_with != VES_FLIGHT_API_VERSION) {
      ::dlclose(handle);
      throw std::invalid_argument("ves::flight::find_algorithm: '" + name_or_path +
                                  "' was built against vesflight.h API version " +
                                  std::to_string(built_with) + ", this program has version " +
                                  std::to_string(VES_FLIGHT_API_VERSION) +
                                  "; rebuild it against this vesflight.h");
    }
  }
  const std::string missing = missing_state_hook_functions(a);
  if (!missing.empty()) {
    ::dlclose(handle);
    throw std::invalid_argument("ves::flight::find_algorithm: '" + name_or_path +
                                "' exports only part of the state hook: " + missing +
                                " missing (export all three flight_state_* functions or none)");
  }
  return a;  // the handle stays open: the algorithm's code must outlive every runner
}

}  // namespace ves::flight
