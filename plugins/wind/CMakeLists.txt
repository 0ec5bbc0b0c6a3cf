weft_add_plugin(wind Wind.cpp Plugin.cpp)
