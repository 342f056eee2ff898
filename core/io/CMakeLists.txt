# Sources of this area are listed here.
