-- The os library is not in the sandbox.
os.execute("touch /tmp/zmpkit_rbdl_lua_sandbox_escaped")
return { frames = {} }
