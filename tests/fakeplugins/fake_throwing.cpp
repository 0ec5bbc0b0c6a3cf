#include <weft/PluginApi.h>

#include <stdexcept>

static void registerThrowing(weft::ComponentRegistrar&) {
    throw std::runtime_error("out of widgets");
}

WEFT_PLUGIN("fake_throwing", "1.0.0", "Throws while registering", registerThrowing)
