"""The world as MuJoCo users see it: the MJCF's naming conventions, its rangefinders and
touch sensors, the model test every world passes, and the self-contained scene files
(``antnav scene``)."""
