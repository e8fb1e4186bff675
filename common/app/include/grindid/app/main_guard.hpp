// Runs a program body and turns any escaping exception into a clear message and exit code 1.
#pragma once

#include <functional>
#include <string>

namespace grindid::app {

int guarded_main(const std::string& program_name, const std::function<int()>& body);

}  // namespace grindid::app
