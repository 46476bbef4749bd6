// hil_plant_node: the plant participant of the distributed bench (started by hil_launcher, or by
// hand with the same options).
#include "hgv/node/node_main.h"
#include "plant_node.h"

int main(int argc, char** argv) {
  return hgv::dds::NodeMain<hgv::participants::PlantNode>("plant", "HGV bench: plant participant",
                                                          argc, argv);
}
