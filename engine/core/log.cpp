#include "engine/core/log.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace fx {
namespace {

const char* levelName(LogLevel l) {
  switch (l) {
    case LogLevel::debug: return "debug";
    case LogLevel::info: return "info";
    case LogLevel::warning: return "warning";
    case LogLevel::error: return "error";
  }
  return "?";
}

void defaultSink(LogLevel level, std::string_view message) {
  static const bool verbose = std::getenv("FXGRAPH_VERBOSE") != nullptr;
  if (level < LogLevel::warning && !verbose) return;
  std::fprintf(stderr, "fxgraph: %s: %.*s\n", levelName(level), int(message.size()),
               message.data());
}

std::mutex& sinkMutex() {
  static std::mutex m;
  return m;
}

LogSink& sink() {
  static LogSink s = defaultSink;
  return s;
}

}  // namespace

LogSink setLogSink(LogSink newSink) {
  std::lock_guard<std::mutex> lock(sinkMutex());
  LogSink old = std::move(sink());
  sink() = newSink ? std::move(newSink) : LogSink(defaultSink);
  return old;
}

void log(LogLevel level, std::string_view message) {
  std::lock_guard<std::mutex> lock(sinkMutex());
  sink()(level, message);
}

}  // namespace fx
