// ttesim command line (work in progress in this commit).
int main() { return 0; }
