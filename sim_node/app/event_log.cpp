#include "event_log.hpp"

#include <unistd.h>

#include <stdexcept>

#include "physics/common/fnv1a.hpp"

namespace ves::app {
namespace {

// One CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

EventLog::EventLog(const std::string& path, const io::StateFileReader* restore) : path_(path) {
  if (path_.empty()) return;
  if (!restore) {
    file_.reset(std::fopen(path_.c_str(), "w"));
    if (!file_)
      throw std::invalid_argument("cannot write the events file '" + path_ + "' (option output)");
    write_text("time_s,kind,text,source\n");
    return;
  }
  const std::vector<std::int64_t> at = restore->get_int64s("events.file", {2});
  const std::uint64_t bytes = static_cast<std::uint64_t>(at[0]);
  file_.reset(std::fopen(path_.c_str(), "r+"));
  if (!file_)
    throw std::runtime_error("cannot continue the events file '" + path_ +
                             "' of the checkpointed run: it cannot be opened");
  std::string head(bytes, '\0');
  const std::size_t got = std::fread(head.data(), 1, head.size(), file_.get());
  if (got != bytes || fnv1a64(head) != static_cast<std::uint64_t>(at[1]))
    throw std::runtime_error("cannot continue the events file '" + path_ +
                             "': it is not the checkpointed run's (or is shorter)");
  if (::ftruncate(fileno(file_.get()), static_cast<off_t>(bytes)) != 0)
    throw std::runtime_error("cannot cut the events file '" + path_ + "' back to the checkpoint");
  std::fseek(file_.get(), 0, SEEK_END);
  bytes_ = bytes;
  hash_ = Fnv1a64(static_cast<std::uint64_t>(at[1]));
}

void EventLog::write_text(const std::string& text) {
  std::fputs(text.c_str(), file_.get());
  std::fflush(file_.get());
  bytes_ += text.size();
  hash_.add_text(text);
}

void EventLog::record(double t_s, const std::string& kind, const std::string& text,
                      const std::string& source) {
  EventData e;
  e.time_s = t_s;
  e.kind = kind;
  const bool key_answer = kind == "key_handled" || kind == "key_unhandled";
  e.text = source.empty() || key_answer ? text : text + " [" + source + "]";
  pending_.push_back(e);
  if (file_) {
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%.17g", t_s);
    write_text(std::string(time_text) + "," + csv_field(kind) + "," + csv_field(text) + "," +
               csv_field(source) + "\n");
  }
}

std::vector<EventData> EventLog::take() {
  std::vector<EventData> out;
  out.swap(pending_);
  return out;
}

void EventLog::save_checkpoint(io::StateFileWriter& w) const {
  w.put_int64s("events.file",
               {static_cast<std::int64_t>(bytes_), static_cast<std::int64_t>(hash_.value())});
}

}  // namespace ves::app
