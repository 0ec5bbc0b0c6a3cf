weft_add_plugin(implicit_euler ImplicitEuler.cpp BlockSystem.cpp SpringGraphPreconditioner.cpp
                 Plugin.cpp)
