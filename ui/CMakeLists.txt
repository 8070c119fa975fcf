# ui: ImGui widgets that edit a TransferFunction& and RenderSettings&. Filled in by the GUI work.
