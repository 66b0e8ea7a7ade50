// placeholder until the workbench lands
