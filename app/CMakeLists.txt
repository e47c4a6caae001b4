# The `vca` command line. Each subcommand is one src/cmd_<name>.cpp, registered in commands.hpp
# and main.cpp. (The target is enabled once `vca mesh` lands; see issue 2.)
