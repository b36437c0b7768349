# The libraries of the program and which may use which (manual/architecture.md, "Build targets and
# the link graph"). Read by src/CMakeLists.txt, which makes the targets, and by
# tests/check_includes.cmake, which checks every #include against it; the table in the manual is
# checked against it too, so the three cannot drift apart.
#
# seastrip_uses_<lib>: the libraries whose headers <lib>'s files include directly. Each library keeps
# its headers in an include root of its own in the build tree, so a file sees only the headers of its
# own library, of the libraries it uses and of what those use (links are PUBLIC), and an #include of
# any other library fails to compile.
# seastrip_headers_<lib>: libraries whose headers <lib> may include without linking them: plain data
# only. One such edge: ch.2 builds the Ship from the Deck's fields (deck/deck.hpp, a struct with no
# code), while the deck's checks of meaning use ch.2's hydrostatics and dispersion relation (deck
# links ch02). The chapters after ch.2 see neither (the include root is ch02's own, PRIVATE).
#
# Library <lib> is the folder src/<lib>/ (chNN: the folder src/chNN_*/), built as seastrip_<lib>;
# pipeline is the files directly in src/ (pipeline.cpp, pipeline.hpp, ...) except main.cpp.
set(SEASTRIP_LIBRARIES core ch02 deck ch03 ch04 ch05 ch06 ch07 ch08 ch09 ch10 ch11 pipeline report cli)

set(seastrip_uses_core "")
set(seastrip_uses_ch02 core)
set(seastrip_headers_ch02 deck)
set(seastrip_uses_deck core ch02)
set(seastrip_uses_ch03 core ch02)
set(seastrip_uses_ch04 core ch02 ch03)
set(seastrip_uses_ch05 core ch02 ch03)
set(seastrip_uses_ch06 core ch02 ch03 ch05)
set(seastrip_uses_ch07 core ch02 ch04 ch05 ch06)
set(seastrip_uses_ch08 core ch02 ch03 ch04 ch05 ch06 ch07)
set(seastrip_uses_ch09 core ch02 ch03 ch05 ch06 ch07)
set(seastrip_uses_ch10 core)
set(seastrip_uses_ch11 core ch02 ch05 ch06 ch07 ch08 ch09 ch10)
set(seastrip_uses_pipeline core deck ch02 ch03 ch04 ch05 ch06 ch07 ch08 ch09 ch10 ch11)
set(seastrip_uses_report core deck ch02 pipeline ch07 ch11)
set(seastrip_uses_cli core deck ch03)
