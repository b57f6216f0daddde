This is not a robot description.
Just text.
