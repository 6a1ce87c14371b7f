// `bucketdem calibrate` (calibrate_command.cpp): declared here rather than in
// commands.h so that the command stays in its own files.
#pragma once

#include "app/commands.h"

namespace app {

int calibrate_command(const Args& args);

}  // namespace app
