#pragma once
// SIGINT/SIGTERM end the main loops cleanly (stats still written).

namespace hgv::can {
void InstallStopHandlers();
bool StopRequested();
}  // namespace hgv::can
