// The browser's frame clear: a pass whose Script clears the host's framebuffer (colour
// and depth) and draws nothing. The runtime clears only through passes, so the browser
// and the reload benchmark start every frame by applying this one.
float4 ClearColor = {0.06, 0.06, 0.08, 1.0};
float ClearDepth = 1.0;

float4 ClearVS(float3 position : POSITION) : POSITION { return float4(position, 1.0); }
float4 ClearPS() : COLOR0 { return ClearColor; }

technique Clear
{
    pass Frame
    <
        string Script = "RenderColorTarget0=; RenderDepthStencilTarget=; ClearSetColor=ClearColor; ClearSetDepth=ClearDepth; Clear=Color; Clear=Depth;";
    >
    {
        VertexShader = compile vs_3_0 ClearVS();
        PixelShader = compile ps_3_0 ClearPS();
    }
}
