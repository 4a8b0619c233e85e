"""cfik model_gen: robot model files (YAML) -> constexpr, fixed-size C++ kinematics headers.

Layers: `yaml_nodes` reads YAML keeping line numbers, `model` validates it into plain data,
`chain` turns any convention into one chain of fixed transforms and revolute axes, `symbolic`
folds the constants, `emit` renders the templates. `urdf` imports a URDF chain.
"""

__version__ = "1.1.0"
