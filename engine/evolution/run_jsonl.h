// The lines of a run's evolve.jsonl, the machine-readable twin of evolve.log: one JSON object a
// line, each with "event" ("start", "resume", "session", "generation", "note", "finished",
// "interrupted") and "time" (UTC, ISO 8601), then the event's fields. Numbers are written to
// read back exactly; a value that is not finite is null.
#pragma once

#include <string>
#include <string_view>

#include "engine/evolution/evolution.h"

namespace animat {

class JsonLine {
 public:
  explicit JsonLine(std::string_view event);
  JsonLine& add(std::string_view key, std::string_view text);
  JsonLine& add(std::string_view key, const char* text) { return add(key, std::string_view(text)); }
  JsonLine& add(std::string_view key, double v);
  JsonLine& add(std::string_view key, long long v);
  JsonLine& add(std::string_view key, int v) { return add(key, static_cast<long long>(v)); }
  // The object, closed, with its newline.
  std::string text() const { return text_ + "}\n"; }

 private:
  void key(std::string_view k);
  std::string text_;
};

// A generation's row of generations.csv as an event.
JsonLine generation_event(const GenerationStats& g);

// Text as a JSON string, quotes included.
std::string json_string(std::string_view text);

}  // namespace animat
