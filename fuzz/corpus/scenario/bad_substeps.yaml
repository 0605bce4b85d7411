name: x
observer_substeps: 2.5
