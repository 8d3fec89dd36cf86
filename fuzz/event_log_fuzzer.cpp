// The event log of a recorded teaching session (`ilosa teach --replay DIR` reads DIR/events.csv):
// any file gives a log or InvalidInput naming the line, and a log it gives writes back to a file
// that reads as the same log (what a recording of a replay would hold).
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.hpp"
#include "session/event_log.hpp"

// After the log is accepted nothing may throw: an exception there escapes and fails the run.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string csv(reinterpret_cast<const char*>(data), size);
  ilosa::session::EventLog log;
  try {
    log = ilosa::session::EventLog::parse(csv, "events.csv");
  } catch (const ilosa::InvalidInput&) {
    return 0;
  }
  for (const auto& record : log.records())
    if (record.type == ilosa::session::EventRecord::Type::kInput) record.input.validate();
  const std::string written = log.to_csv();
  const auto again = ilosa::session::EventLog::parse(written, "events.csv (written)");
  if (again.to_csv() != written) __builtin_trap();
  return 0;
}
