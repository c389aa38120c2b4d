#include <iostream>
int main() { std::cout << "arfds\n"; return 0; }
