weft_add_plugin(air_drag AirDrag.cpp Plugin.cpp)
