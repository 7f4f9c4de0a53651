// The rotordyn command-line program. All logic lives in src/rotordyn/app/.
#include "rotordyn/app/cli.hpp"

int main(int argc, char** argv) { return rotordyn::app::run_cli(argc, argv); }
