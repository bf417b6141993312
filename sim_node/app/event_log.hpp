// EventLog: the events of one run (script lines that fired, keys, clamps, faults, flight node
// lost/back, restores, ...) kept for the Events topic and written to OUTPUT.events.csv (time_s,
// kind, text, source; RFC 4180 quoting), one flushed line per event so a killed run keeps every
// event so far. A restored run continues the file from the checkpoint (what a killed run wrote
// after it is cut off; the part before must be this run's, checked by a hash).
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "io/state_file.hpp"
#include "messages.hpp"
#include "physics/common/fnv1a.hpp"

namespace ves::app {

class EventLog {
 public:
  // Without a path: events are only kept for take(). With `restore`, the file continues from
  // the checkpoint's position (std::runtime_error naming the file when it does not fit).
  explicit EventLog(const std::string& path = "", const io::StateFileReader* restore = nullptr);

  // An event at time t_s. Key answers (kind key_handled / key_unhandled) carry exactly the key
  // as text (viewers match it); other events name their source in the text.
  void record(double t_s, const std::string& kind, const std::string& text,
              const std::string& source);
  std::vector<EventData> take();  // since the last call
  const std::string& path() const { return path_; }

  void save_checkpoint(io::StateFileWriter& w) const;  // variable "events.file"

 private:
  void write_text(const std::string& text);
  struct FileCloser {
    void operator()(std::FILE* f) const {
      if (f != nullptr) std::fclose(f);
    }
  };
  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::uint64_t bytes_ = 0;  // bytes in the file
  Fnv1a64 hash_;             // FNV-1a 64 of them
  std::vector<EventData> pending_;
};

}  // namespace ves::app
