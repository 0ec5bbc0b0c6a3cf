#pragma once
// Symbol visibility. libweft exports its whole public API (default visibility); plugins are
// built with hidden visibility and export nothing but their entry point (PluginApi.h).

#define WEFT_PLUGIN_EXPORT __attribute__((visibility("default")))
