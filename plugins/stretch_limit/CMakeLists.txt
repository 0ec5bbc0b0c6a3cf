weft_add_plugin(stretch_limit StretchLimit.cpp Plugin.cpp)
