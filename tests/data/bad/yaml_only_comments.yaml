# A file with nothing but comments.
# expect: the scene is empty
