// The headers' translation units are compiled beside this one; the program only has to link and run.
int main() { return 0; }
