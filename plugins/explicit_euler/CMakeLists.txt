weft_add_plugin(explicit_euler ExplicitEuler.cpp Plugin.cpp)
