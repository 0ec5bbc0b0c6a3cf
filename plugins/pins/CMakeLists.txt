weft_add_plugin(pins Pins.cpp Plugin.cpp)
