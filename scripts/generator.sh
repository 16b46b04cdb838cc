# Sourced by scripts/quickstart, test and fuzz: prints the generator argument
# for a fresh build directory ($1). Ninja, because CMake's Makefiles make a
# target's sources wait until every library it links is archived, which idles
# one of two cores at each library's last file; an existing build directory
# keeps the generator it was made with (CMake refuses to switch).
generatorFor() {
  if [ ! -f "$1/CMakeCache.txt" ]; then
    echo "-GNinja"
  fi
}
