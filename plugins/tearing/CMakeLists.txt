weft_add_plugin(tearing Tearing.cpp Plugin.cpp)
