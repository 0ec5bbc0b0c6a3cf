weft_add_plugin(gravity Gravity.cpp Plugin.cpp)
