# The caustics lab: given code (noise, water mesh, light, floor view, scenes, sweep) plus the
# student files surface.cpp, caustics.cpp and view.cpp (lab.toml's student_files).
gfx_add_lab(NAME caustics MAIN main.cpp SOURCES given.cpp scenes.cpp sweep.cpp)
