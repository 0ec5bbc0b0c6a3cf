// A shared library that is not a Weft plugin: it has no weft_plugin_entry.
extern "C" int weft_fake_unrelated_function() { return 42; }
