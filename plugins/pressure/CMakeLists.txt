weft_add_plugin(pressure Pressure.cpp ClosedSurface.cpp Plugin.cpp)
