// A plugin as built against the headers of another Weft release: its build key carries
// that release's version, so this Weft must refuse it and show both keys.

#include <weft/PluginApi.h>

#undef WEFT_VERSION_STRING
#define WEFT_VERSION_STRING "0.0.9"

namespace {
void registerNothing(weft::ComponentRegistrar&) {}
}  // namespace

WEFT_PLUGIN("faulty_other_version", "1.0.0", "Built against Weft 0.0.9", registerNothing)
