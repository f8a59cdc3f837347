// Minimal logging with a replaceable sink, so tests and the viewer can capture messages
// (GL debug output included) instead of scraping stderr.
#pragma once

#include <functional>
#include <string_view>

namespace fx {

enum class LogLevel { debug, info, warning, error };

using LogSink = std::function<void(LogLevel, std::string_view)>;

// Replaces the sink and returns the previous one. The default sink prints warnings and errors
// to stderr (and debug/info when FXGRAPH_VERBOSE is set).
LogSink setLogSink(LogSink sink);

void log(LogLevel level, std::string_view message);

}  // namespace fx
