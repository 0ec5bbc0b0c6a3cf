weft_add_plugin(springs SpringForce.cpp Plugin.cpp)
