# self-checking examples
