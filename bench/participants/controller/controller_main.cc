// hil_controller_node: the controller participant of the distributed bench (started by
// hil_launcher, or by hand with the same options). Which controller runs comes with the start.
#include "controller_node.h"
#include "hgv/node/node_main.h"

int main(int argc, char** argv) {
  return hgv::dds::NodeMain<hgv::participants::ControllerNode>(
      "controller", "HGV bench: controller participant", argc, argv);
}
