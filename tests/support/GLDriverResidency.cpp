#include "GLDriverResidency.h"

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace weft::test {

void keepGLDriverLoaded() {
    std::vector<std::string> drivers;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* found) {
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            if (name.ends_with("_dri.so"))
                static_cast<std::vector<std::string>*>(found)->push_back(name);
            return 0;
        },
        &drivers);
    // RTLD_NOLOAD: only a library already loaded; RTLD_NODELETE: never unloaded after this.
    // The handle is deliberately kept, one more reference the driver never loses.
    for (const std::string& driver : drivers)
        dlopen(driver.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
}

}  // namespace weft::test
