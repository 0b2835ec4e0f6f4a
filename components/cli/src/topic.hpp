// phri topic: DDS tooling on phri's topic table (list, a synthetic publisher, a watcher).
#pragma once

#include <CLI/CLI.hpp>

namespace phri::topic_cli {
void addCommands(CLI::App& app, int& rc);
}
