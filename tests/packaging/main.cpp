// The self-containment test is its compilation; running it only confirms the link.
int main() { return 0; }
