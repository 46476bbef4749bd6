#pragma once
// Where the participant executables are (set by CMake from the targets' locations).

namespace hgv::launcher {

#ifndef HGV_PLANT_NODE_EXE
#error "HGV_PLANT_NODE_EXE must be defined by the build"
#endif
inline constexpr const char* kPlantNodeExe = HGV_PLANT_NODE_EXE;
inline constexpr const char* kControllerNodeExe = HGV_CONTROLLER_NODE_EXE;
inline constexpr const char* kDdsBridgeExe = HGV_DDS_BRIDGE_EXE;          // "" if not built
inline constexpr const char* kServoEmulatorExe = HGV_SERVO_EMULATOR_EXE;  // "" if not built
inline constexpr const char* kGatewayExe = HGV_GATEWAY_EXE;               // "" if not built
inline constexpr const char* kLinkEmulatorExe = HGV_LINK_EMULATOR_EXE;
inline constexpr const char* kSelfExe = HGV_LAUNCHER_EXE;
inline constexpr const char* kSourceDir = HGV_SOURCE_DIR;

}  // namespace hgv::launcher
