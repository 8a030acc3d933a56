// A probe of the layering (CMakeLists.txt, "the layering is enforced by the build"): compiled
// against a module that links lrwalk_control it builds; against one that does not (a model:
// physics knows no controller) the include is not found and the build fails.
#include "lrwalk/control/layout.hpp"

int lrwalk_layering_probe() { return lrwalk::control::ChannelLayout{}.num_inputs(); }
