#include "fault_schedule.hpp"

#include <algorithm>
#include <limits>

#include "physics/common/number_text.hpp"

namespace ves::app {

namespace {

// Checkpoint layout per active fault: integers {id, kind, target 0, target 1, memo size} and
// doubles {start, clear, duration, magnitude 0..2}; the memos are concatenated.
constexpr std::size_t kInts = 3 + io::kMaxFaultTargets;
constexpr std::size_t kReals = 3 + io::kMaxFaultMagnitudes;

}  // namespace

void FaultSchedule::start(const io::Fault& fault, double t_s, const std::string& source,
                          FaultEngine& engine, EventLog& log) {
  ActiveFault a;
  a.id = next_id_;
  a.fault = fault;
  a.start_s = t_s;
  a.clear_s = fault.permanent() ? std::numeric_limits<double>::infinity() : t_s + fault.duration_s;
  a.source = source;
  const std::string refused = engine.fault_started(a);
  if (!refused.empty()) {
    log.record(t_s, "fault_rejected", fault.describe() + ": " + refused, source);
    return;
  }
  ++next_id_;
  active_.push_back(a);
  engine.apply_active_faults(active_);
  log.record(t_s, "fault_start", fault.describe(), source);
}

void FaultSchedule::clear_due(double t_s, FaultEngine& engine, EventLog& log) {
  while (true) {
    // The due fault that clears first (ties: the one started first).
    auto due = active_.end();
    for (auto it = active_.begin(); it != active_.end(); ++it)
      if (it->clear_s <= t_s && (due == active_.end() || it->clear_s < due->clear_s)) due = it;
    if (due == active_.end()) return;
    const ActiveFault cleared = *due;
    active_.erase(due);
    engine.fault_cleared(cleared);
    engine.apply_active_faults(active_);
    log.record(
        t_s, "fault_clear",
        cleared.fault.describe() + ", active since t=" + exact_number_text(cleared.start_s) + " s",
        cleared.source);
  }
}

double FaultSchedule::next_clear_s() const {
  double t = std::numeric_limits<double>::infinity();
  for (const ActiveFault& a : active_) t = std::min(t, a.clear_s);
  return t;
}

bool FaultSchedule::is_active(io::FaultKind kind, std::int32_t tether) const {
  return std::any_of(active_.begin(), active_.end(), [&](const ActiveFault& a) {
    return a.fault.kind == kind && a.fault.tether() == tether;
  });
}

void FaultSchedule::save_checkpoint(io::StateFileWriter& w) const {
  std::vector<std::int64_t> ints;
  std::vector<double> reals, memo;
  std::string sources;
  for (const ActiveFault& a : active_) {
    ints.insert(ints.end(),
                {static_cast<std::int64_t>(a.id), static_cast<std::int64_t>(a.fault.kind)});
    for (std::int32_t t : a.fault.target) ints.push_back(t);
    ints.push_back(static_cast<std::int64_t>(a.memo.size()));
    reals.insert(reals.end(), {a.start_s, a.clear_s, a.fault.duration_s});
    reals.insert(reals.end(), a.fault.magnitude.begin(), a.fault.magnitude.end());
    memo.insert(memo.end(), a.memo.begin(), a.memo.end());
    sources += a.source + "\n";
  }
  w.put_int64s("faults.next_id", {static_cast<std::int64_t>(next_id_)});
  w.put_int64s("faults.active_int", ints, {active_.size(), kInts});
  w.put_doubles("faults.active_real", reals, {active_.size(), kReals});
  w.put_doubles("faults.memo", memo);
  w.put_string("faults.sources", sources);
}

void FaultSchedule::restore_checkpoint(const io::StateFileReader& r) {
  active_.clear();
  next_id_ = 1;
  if (!r.has_variable("faults.next_id")) return;  // a checkpoint from before faults existed
  next_id_ = static_cast<std::uint64_t>(r.get_int64s("faults.next_id", {1})[0]);
  const std::vector<std::int64_t> ints = r.get_int64s("faults.active_int");
  const std::size_t n = ints.size() / kInts;
  const std::vector<double> reals = r.get_doubles("faults.active_real", {n, kReals});
  const std::vector<double> memo = r.get_doubles("faults.memo");
  const std::string sources = r.get_string("faults.sources");
  std::size_t memo_at = 0, source_at = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t* in = &ints[k * kInts];
    const double* re = &reals[k * kReals];
    const std::size_t memo_size = static_cast<std::size_t>(in[kInts - 1]);
    const io::FaultKindSpec* spec = nullptr;
    for (const io::FaultKindSpec& s : io::fault_catalogue())
      if (static_cast<std::int64_t>(s.kind) == in[1]) spec = &s;
    if (spec == nullptr || memo_at + memo_size > memo.size())
      throw io::StateFileError(io::StateFileError::Kind::kCorrupt,
                               "checkpoint '" + r.path() +
                                   "': faults.active_int holds an unknown fault kind or memo size");
    ActiveFault a;
    a.id = static_cast<std::uint64_t>(in[0]);
    a.fault.kind = spec->kind;
    for (std::size_t t = 0; t < io::kMaxFaultTargets; ++t)
      a.fault.target[t] = static_cast<std::int32_t>(in[2 + t]);
    a.start_s = re[0];
    a.clear_s = re[1];
    a.fault.duration_s = re[2];
    for (std::size_t m = 0; m < io::kMaxFaultMagnitudes; ++m) a.fault.magnitude[m] = re[3 + m];
    a.memo.assign(memo.begin() + static_cast<long>(memo_at),
                  memo.begin() + static_cast<long>(memo_at + memo_size));
    memo_at += memo_size;
    const std::size_t nl = sources.find('\n', source_at);
    a.source =
        sources.substr(source_at, nl == std::string::npos ? std::string::npos : nl - source_at);
    source_at = nl == std::string::npos ? sources.size() : nl + 1;
    active_.push_back(std::move(a));
  }
}

}  // namespace ves::app
