#include "scx/experiments/cli.h"

int main(int argc, char** argv) { return scx::experiments::runCli(argc, argv); }
