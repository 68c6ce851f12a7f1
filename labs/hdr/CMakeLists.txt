# The hdr lab: given code (assets, resampling, environment maps, scenes) plus
# the student files tonemap.cpp and lighting.cpp (lab.toml's student_files).
gfx_add_lab(NAME hdr MAIN main.cpp SOURCES assets.cpp given.cpp scenes.cpp)
