#include "session/event_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/errors.hpp"

namespace ilosa::session {
namespace {

constexpr const char* kHeader = "tick,time_s,event,command,values,path";
constexpr int kStateValues = 1 + control::kNumJoints + 3 + 4 + 1;

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? " " : "") + number(values[i]);
  return out;
}

// Splits one CSV line into fields (quotes as RFC 4180, no newlines inside fields).
std::vector<std::string> split_line(const std::string& line, const std::string& where) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  require(!in_quotes, where, ": unterminated quote");
  return fields;
}

double parse_double(const std::string& text, const std::string& where) {
  require(!text.empty(), where, ": empty number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  require(end == text.c_str() + text.size() && errno == 0 && std::isfinite(v), where, ": '", text,
          "' is not a finite number");
  return v;
}

long parse_tick(const std::string& text, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  require(!text.empty() && end == text.c_str() + text.size() && errno == 0 && v >= 0, where,
          ": tick '", text, "' is not a non-negative integer");
  return v;
}

std::vector<double> parse_values(const std::string& text, std::size_t expected,
                                 const std::string& where) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) out.push_back(parse_double(token, where + ", values"));
  require(out.size() == expected, where, ", values: expected ", expected, " numbers, got ",
          out.size(), " ('", text, "')");
  return out;
}

}  // namespace

void EventLog::add_input(long tick, double time_s, const SessionInput& input) {
  EventRecord r;
  r.type = EventRecord::Type::kInput;
  r.tick = tick;
  r.time_s = time_s;
  r.input = input;
  records_.push_back(std::move(r));
}

void EventLog::add_state(long tick, const control::RobotState& state) {
  EventRecord r;
  r.type = EventRecord::Type::kState;
  r.tick = tick;
  r.time_s = state.time_s;
  r.state.time_s = state.time_s;
  r.state.q_rad = state.q_rad;
  r.state.p_WE_m = state.p_WE_m;
  r.state.Q_WE = state.Q_WE;
  r.state.gripper_width_m = state.gripper_width_m;
  records_.push_back(std::move(r));
}

void EventLog::add_end(long tick, double time_s) {
  EventRecord r;
  r.type = EventRecord::Type::kEnd;
  r.tick = tick;
  r.time_s = time_s;
  records_.push_back(std::move(r));
}

std::string EventLog::to_csv() const {
  std::string out = std::string(kHeader) + "\n";
  for (const EventRecord& r : records_) {
    std::string event, command, values, path;
    switch (r.type) {
      case EventRecord::Type::kEnd:
        event = "end";
        break;
      case EventRecord::Type::kState: {
        event = "state";
        const auto& s = r.state;
        std::vector<double> v{s.time_s};
        for (int j = 0; j < control::kNumJoints; ++j) v.push_back(s.q_rad(j));
        v.insert(v.end(), {s.p_WE_m.x(), s.p_WE_m.y(), s.p_WE_m.z(), s.Q_WE.w(), s.Q_WE.x(),
                           s.Q_WE.y(), s.Q_WE.z(), s.gripper_width_m});
        values = joined(v);
        break;
      }
      case EventRecord::Type::kInput: {
        const SessionInput& in = r.input;
        event = input_kind_name(in.kind);
        if (in.kind == InputKind::kHandForce || in.kind == InputKind::kTeleop)
          values = joined({in.value.x(), in.value.y(), in.value.z()});
        if (in.kind == InputKind::kGripper) values = number(in.value.x());
        if (in.kind == InputKind::kCommand) {
          command = command_name(in.command);
          path = quoted(in.path);
        }
        break;
      }
    }
    out += std::to_string(r.tick) + "," + number(r.time_s) + "," + event + "," + command + "," +
           values + "," + path + "\n";
  }
  return out;
}

void EventLog::write(const std::string& path) const { write_file_atomically(path, to_csv()); }

EventLog EventLog::parse(const std::string& csv, const std::string& source) {
  EventLog log;
  std::istringstream in(csv);
  std::string line;
  long line_number = 0;
  long last_tick = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = source + " line " + std::to_string(line_number);
    if (line_number == 1) {
      require(line == kHeader, where, ": the header must be '", kHeader, "', got '", line, "'");
      continue;
    }
    if (line.empty()) continue;
    require(!log.ended(), where, ": an event after the end event");
    const auto f = split_line(line, where);
    require(f.size() == 6, where, ": expected 6 fields, got ", f.size());
    EventRecord r;
    r.tick = parse_tick(f[0], where);
    require(r.tick >= last_tick, where, ": tick ", r.tick, " is before the previous one (",
            last_tick, ")");
    last_tick = r.tick;
    r.time_s = parse_double(f[1], where + ", time_s");
    const std::string& event = f[2];
    if (event == "end") {
      r.type = EventRecord::Type::kEnd;
    } else if (event == "state") {
      r.type = EventRecord::Type::kState;
      const auto v = parse_values(f[4], kStateValues, where);
      auto& s = r.state;
      s.time_s = v[0];
      for (int j = 0; j < control::kNumJoints; ++j) s.q_rad(j) = v[1 + j];
      s.p_WE_m = Eigen::Vector3d(v[8], v[9], v[10]);
      s.Q_WE = Eigen::Quaterniond(v[11], v[12], v[13], v[14]);
      s.gripper_width_m = v[15];
    } else {
      r.type = EventRecord::Type::kInput;
      SessionInput& input = r.input;
      input.kind = parse_input_kind(event, where + ", event");
      if (input.kind == InputKind::kHandForce || input.kind == InputKind::kTeleop) {
        const auto v = parse_values(f[4], 3, where);
        input.value = Eigen::Vector3d(v[0], v[1], v[2]);
      } else if (input.kind == InputKind::kGripper) {
        input.value.x() = parse_values(f[4], 1, where)[0];
      } else if (input.kind == InputKind::kCommand) {
        input.command = parse_command(f[3], where + ", command");
        input.path = f[5];
      }
      try {
        input.validate();
      } catch (const InvalidInput& e) {
        throw InvalidInput(where + ": " + e.what());
      }
    }
    log.records_.push_back(std::move(r));
  }
  require(line_number >= 1, source, ": empty event log (no header)");
  return log;
}

EventLog EventLog::read(const std::string& path) { return parse(read_file(path), path); }

}  // namespace ilosa::session
