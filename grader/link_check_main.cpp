// The main() of the link checks (CMakeLists.txt): never run, only linked.
int main() { return 0; }
